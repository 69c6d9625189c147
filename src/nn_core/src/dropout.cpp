#include "nn_core/dropout.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include "op_support.hpp"

namespace nn_core {

namespace {
void check_probability(float p) {
  if (!(p >= 0.0f && p < 1.0f)) {
    throw std::invalid_argument("dropout: p must be in [0, 1), got " + std::to_string(p));
  }
}
}  // namespace

Tensor dropout(const Tensor& x, float p, bool training, Generator& generator) {
  detail::require_defined("dropout", x);
  check_probability(p);
  if (!training || p == 0.0f) return x;
  const int64_t n = x.numel();
  const float scale = 1.0f / (1.0f - p);
  auto mask = std::make_shared<FloatBuffer>(static_cast<size_t>(n));
  float* keep = mask->data();
  generator.fill_uniform(keep, n);  // then uniform < p drops, without a branch per element
  for (int64_t i = 0; i < n; ++i) keep[i] = keep[i] < p ? 0.0f : scale;
  Tensor out = detail::empty_like_shape(x.shape());
  detail::array(out.data(), n) =
      detail::array(x.data(), n) * detail::array(static_cast<const float*>(mask->data()), n);
  detail::record(
      out,
      [mask, n](TensorImpl& output, const auto& inputs) {
        detail::array(detail::grad_target(*inputs[0]), n) +=
            detail::array(static_cast<const float*>(output.grad.data()), n) *
            detail::array(static_cast<const float*>(mask->data()), n);
      },
      x);
  return out;
}

Dropout::Dropout(float p, uint64_t seed) : p_(p), generator_(seed) {
  check_probability(p);
  register_generator("generator", &generator_);
}

Tensor Dropout::forward(const Tensor& input) {
  return dropout(input, p_, is_training(), generator_);
}

}  // namespace nn_core
