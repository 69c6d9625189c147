#include "nn_core/reduction.hpp"

#include "op_support.hpp"

namespace nn_core {

namespace {

/// Sums x viewed as (outer, n, inner) over the middle axis, times `scale`.
Tensor reduce_axis(const char* name, const Tensor& x, int axis, bool keepdim, bool average) {
  detail::require_defined(name, x);
  const int a = x.shape().normalize_axis(axis);
  const int64_t outer = x.shape().outer(a);
  const int64_t n = x.shape()[a];
  const int64_t inner = x.shape().inner(a);
  const float scale = average ? 1.0f / static_cast<float>(n) : 1.0f;
  Tensor out = detail::empty_like_shape(keepdim ? x.shape().with(a, 1) : x.shape().without(a));
  const float* px = x.data();
  float* po = out.data();
  for (int64_t o = 0; o < outer; ++o) {
    auto acc = detail::array(po + o * inner, inner);
    acc.setZero();
    for (int64_t k = 0; k < n; ++k) acc += detail::array(px + (o * n + k) * inner, inner);
    acc *= scale;
  }
  detail::record(
      out,
      [outer, n, inner, scale](TensorImpl& output, const auto& inputs) {
        float* gx = detail::grad_target(*inputs[0]);
        const float* g = output.grad.data();
        for (int64_t o = 0; o < outer; ++o) {
          const auto go = detail::array(g + o * inner, inner);
          for (int64_t k = 0; k < n; ++k)
            detail::array(gx + (o * n + k) * inner, inner) += go * scale;
        }
      },
      x);
  return out;
}

Tensor reduce_all(const char* name, const Tensor& x, bool average) {
  detail::require_defined(name, x);
  const int64_t n = x.numel();
  const float scale = average ? 1.0f / static_cast<float>(n) : 1.0f;
  Tensor out = detail::empty_like_shape(Shape{});
  out.data()[0] = detail::array(x.data(), n).sum() * scale;
  detail::record(
      out,
      [scale](TensorImpl& output, const auto& inputs) {
        const int64_t n = static_cast<int64_t>(inputs[0]->data.size());
        detail::array(detail::grad_target(*inputs[0]), n) += output.grad[0] * scale;
      },
      x);
  return out;
}

}  // namespace

Tensor sum(const Tensor& x) {
  return reduce_all("sum", x, false);
}

Tensor sum(const Tensor& x, int axis, bool keepdim) {
  return reduce_axis("sum", x, axis, keepdim, false);
}

Tensor mean(const Tensor& x) {
  return reduce_all("mean", x, true);
}

Tensor mean(const Tensor& x, int axis, bool keepdim) {
  return reduce_axis("mean", x, axis, keepdim, true);
}

}  // namespace nn_core
