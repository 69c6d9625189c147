#include "nn_core/arithmetic.hpp"

#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

Shape broadcast_shape(const Shape& a, const Shape& b, const char* op) {
  const int rank = std::max(a.rank(), b.rank());
  std::vector<int64_t> dims(rank);
  for (int i = 0; i < rank; ++i) {
    const int ia = a.rank() - rank + i;
    const int ib = b.rank() - rank + i;
    const int64_t da = ia >= 0 ? a[ia] : 1;
    const int64_t db = ib >= 0 ? b[ib] : 1;
    if (da != db && da != 1 && db != 1) {
      throw std::invalid_argument(std::string(op) + ": shapes " + a.str() + " and " + b.str() +
                                  " do not broadcast");
    }
    dims[i] = da == 1 ? db : da;
  }
  return Shape(dims);
}

namespace {

/// Output dimensions and per-input strides (0 where the input is broadcast), padded to rank 4.
struct BroadcastPlan {
  int64_t dims[Shape::kMaxRank];
  int64_t stride_a[Shape::kMaxRank];
  int64_t stride_b[Shape::kMaxRank];
};

void input_strides(const Shape& in, const Shape& out, int64_t* strides) {
  const int pad = Shape::kMaxRank - out.rank();
  int64_t stride = 1;
  for (int i = Shape::kMaxRank - 1; i >= 0; --i) {
    const int axis_out = i - pad;
    const int axis_in = axis_out - (out.rank() - in.rank());
    const int64_t d = axis_out >= 0 && axis_in >= 0 ? in[axis_in] : 1;
    const int64_t dout = axis_out >= 0 ? out[axis_out] : 1;
    strides[i] = (d == 1 && dout != 1) ? 0 : stride;
    stride *= d;
  }
}

BroadcastPlan make_plan(const Shape& a, const Shape& b, const Shape& out) {
  BroadcastPlan plan;
  const int pad = Shape::kMaxRank - out.rank();
  for (int i = 0; i < Shape::kMaxRank; ++i) plan.dims[i] = i < pad ? 1 : out[i - pad];
  input_strides(a, out, plan.stride_a);
  input_strides(b, out, plan.stride_b);
  return plan;
}

/// Calls f(out_index, a_index, b_index) for every output element in row-major order.
template <class F>
void for_each_broadcast(const BroadcastPlan& p, F&& f) {
  int64_t o = 0;
  for (int64_t i0 = 0; i0 < p.dims[0]; ++i0) {
    for (int64_t i1 = 0; i1 < p.dims[1]; ++i1) {
      for (int64_t i2 = 0; i2 < p.dims[2]; ++i2) {
        int64_t ia = i0 * p.stride_a[0] + i1 * p.stride_a[1] + i2 * p.stride_a[2];
        int64_t ib = i0 * p.stride_b[0] + i1 * p.stride_b[1] + i2 * p.stride_b[2];
        const int64_t sa = p.stride_a[3];
        const int64_t sb = p.stride_b[3];
        for (int64_t i3 = 0; i3 < p.dims[3]; ++i3, ++o, ia += sa, ib += sb) f(o, ia, ib);
      }
    }
  }
}

/// Element-wise binary op. `forward(x, y)` gives z; `grad_a(x, y, g)` and `grad_b(x, y, g)` give
/// the contributions of output gradient g to each input's gradient.
template <class Forward, class GradA, class GradB>
Tensor binary_op(const char* name, const Tensor& a, const Tensor& b, Forward forward, GradA grad_a,
                 GradB grad_b) {
  detail::require_defined(name, a);
  detail::require_defined(name, b);
  const Shape out_shape =
      a.shape() == b.shape() ? a.shape() : broadcast_shape(a.shape(), b.shape(), name);
  Tensor out = detail::empty_like_shape(out_shape);
  const float* pa = a.data();
  const float* pb = b.data();
  float* po = out.data();
  const int64_t n = out.numel();
  const bool same = a.shape() == b.shape();
  if (same) {
    for (int64_t i = 0; i < n; ++i) po[i] = forward(pa[i], pb[i]);
  } else if (b.numel() == 1 && a.numel() == n) {
    const float y = pb[0];
    for (int64_t i = 0; i < n; ++i) po[i] = forward(pa[i], y);
  } else {
    for_each_broadcast(make_plan(a.shape(), b.shape(), out_shape),
                       [&](int64_t o, int64_t ia, int64_t ib) { po[o] = forward(pa[ia], pb[ib]); });
  }
  detail::record(
      out,
      [grad_a, grad_b, same](TensorImpl& output, const auto& inputs) {
        TensorImpl& ta = *inputs[0];
        TensorImpl& tb = *inputs[1];
        const float* x = ta.data.data();
        const float* y = tb.data.data();
        const float* g = output.grad.data();
        float* ga = detail::grad_target(ta);
        float* gb = detail::grad_target(tb);
        if (same) {
          const int64_t n = static_cast<int64_t>(output.data.size());
          if (ga != nullptr) {
            for (int64_t i = 0; i < n; ++i) ga[i] += grad_a(x[i], y[i], g[i]);
          }
          if (gb != nullptr) {
            for (int64_t i = 0; i < n; ++i) gb[i] += grad_b(x[i], y[i], g[i]);
          }
          return;
        }
        const BroadcastPlan plan = make_plan(ta.shape, tb.shape, output.shape);
        if (ga != nullptr) {
          for_each_broadcast(plan, [&](int64_t o, int64_t ia, int64_t ib) {
            ga[ia] += grad_a(x[ia], y[ib], g[o]);
          });
        }
        if (gb != nullptr) {
          for_each_broadcast(plan, [&](int64_t o, int64_t ia, int64_t ib) {
            gb[ib] += grad_b(x[ia], y[ib], g[o]);
          });
        }
      },
      a, b);
  return out;
}

}  // namespace

Tensor add(const Tensor& a, const Tensor& b) {
  return binary_op(
      "add", a, b, [](float x, float y) { return x + y; }, [](float, float, float g) { return g; },
      [](float, float, float g) { return g; });
}

Tensor sub(const Tensor& a, const Tensor& b) {
  return binary_op(
      "sub", a, b, [](float x, float y) { return x - y; }, [](float, float, float g) { return g; },
      [](float, float, float g) { return -g; });
}

Tensor mul(const Tensor& a, const Tensor& b) {
  return binary_op(
      "mul", a, b, [](float x, float y) { return x * y; },
      [](float, float y, float g) { return g * y; }, [](float x, float, float g) { return g * x; });
}

Tensor div(const Tensor& a, const Tensor& b) {
  return binary_op(
      "div", a, b, [](float x, float y) { return x / y; },
      [](float, float y, float g) { return g / y; },
      [](float x, float y, float g) { return -g * x / (y * y); });
}

Tensor minimum(const Tensor& a, const Tensor& b) {
  return binary_op(
      "minimum", a, b, [](float x, float y) { return x < y ? x : y; },
      [](float x, float y, float g) { return x < y ? g : (x == y ? 0.5f * g : 0.0f); },
      [](float x, float y, float g) { return y < x ? g : (x == y ? 0.5f * g : 0.0f); });
}

Tensor maximum(const Tensor& a, const Tensor& b) {
  return binary_op(
      "maximum", a, b, [](float x, float y) { return x > y ? x : y; },
      [](float x, float y, float g) { return x > y ? g : (x == y ? 0.5f * g : 0.0f); },
      [](float x, float y, float g) { return y > x ? g : (x == y ? 0.5f * g : 0.0f); });
}

Tensor affine(const Tensor& x, float scale, float shift) {
  detail::require_defined("affine", x);
  Tensor out = detail::empty_like_shape(x.shape());
  detail::array(out.data(), out.numel()) = detail::array(x.data(), x.numel()) * scale + shift;
  detail::record(
      out,
      [scale](TensorImpl& output, const auto& inputs) {
        const int64_t n = static_cast<int64_t>(output.grad.size());
        detail::array(detail::grad_target(*inputs[0]), n) +=
            detail::array(output.grad.data(), n) * scale;
      },
      x);
  return out;
}

Tensor scalar_div(float numerator, const Tensor& x) {
  detail::require_defined("scalar_div", x);
  Tensor out = detail::empty_like_shape(x.shape());
  const int64_t n = x.numel();
  detail::array(out.data(), n) = numerator / detail::array(x.data(), n);
  detail::record(
      out,
      [numerator](TensorImpl& output, const auto& inputs) {
        const int64_t n = static_cast<int64_t>(output.grad.size());
        auto xin = detail::array(inputs[0]->data.data(), n);
        detail::array(detail::grad_target(*inputs[0]), n) -=
            detail::array(output.grad.data(), n) * numerator / xin.square();
      },
      x);
  return out;
}

}  // namespace nn_core
