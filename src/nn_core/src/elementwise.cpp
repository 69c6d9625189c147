#include "nn_core/elementwise.hpp"

#include <cmath>
#include <unsupported/Eigen/SpecialFunctions>

#include "op_support.hpp"

namespace nn_core {

namespace {

using detail::ArrayMap;
using detail::ConstArrayMap;

/// Element-wise unary op on Eigen arrays. `forward(x, y)` writes y; `backward(x, y, g, dx)` adds
/// the input gradient into dx. Both get whole-tensor maps, so Eigen vectorises them.
template <class Forward, class Backward>
Tensor unary_op(const char* name, const Tensor& x, Forward forward, Backward backward) {
  detail::require_defined(name, x);
  Tensor out = detail::empty_like_shape(x.shape());
  const int64_t n = x.numel();
  ArrayMap y = detail::array(out.data(), n);
  forward(detail::array(x.data(), n), y);
  detail::record(
      out,
      [backward](TensorImpl& output, const auto& inputs) {
        const int64_t n = static_cast<int64_t>(output.data.size());
        ArrayMap dx = detail::array(detail::grad_target(*inputs[0]), n);
        const TensorImpl& in = *inputs[0];
        const TensorImpl& out = output;
        backward(detail::array(in.data.data(), n), detail::array(out.data.data(), n),
                 detail::array(out.grad.data(), n), dx);
      },
      x);
  return out;
}

}  // namespace

Tensor exp(const Tensor& x) {
  return unary_op(
      "exp", x, [](ConstArrayMap a, ArrayMap y) { y = a.exp(); },
      [](ConstArrayMap, ConstArrayMap y, ConstArrayMap g, ArrayMap dx) { dx += g * y; });
}

Tensor log(const Tensor& x) {
  return unary_op(
      "log", x, [](ConstArrayMap a, ArrayMap y) { y = a.log(); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) { dx += g / a; });
}

Tensor sqrt(const Tensor& x) {
  return unary_op(
      "sqrt", x, [](ConstArrayMap a, ArrayMap y) { y = a.sqrt(); },
      [](ConstArrayMap, ConstArrayMap y, ConstArrayMap g, ArrayMap dx) { dx += 0.5f * g / y; });
}

Tensor abs(const Tensor& x) {
  return unary_op(
      "abs", x, [](ConstArrayMap a, ArrayMap y) { y = a.abs(); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) { dx += g * a.sign(); });
}

Tensor pow(const Tensor& x, float exponent) {
  if (exponent == 2.0f) return square(x);
  return unary_op(
      "pow", x, [exponent](ConstArrayMap a, ArrayMap y) { y = a.pow(exponent); },
      [exponent](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        dx += g * exponent * a.pow(exponent - 1.0f);
      });
}

Tensor square(const Tensor& x) {
  return unary_op(
      "square", x, [](ConstArrayMap a, ArrayMap y) { y = a.square(); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) { dx += 2.0f * g * a; });
}

Tensor clamp(const Tensor& x, float low, float high) {
  return unary_op(
      "clamp", x, [low, high](ConstArrayMap a, ArrayMap y) { y = a.max(low).min(high); },
      [low, high](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        dx += ((a >= low) && (a <= high)).select(g, 0.0f);
      });
}

Tensor relu(const Tensor& x) {
  return unary_op(
      "relu", x, [](ConstArrayMap a, ArrayMap y) { y = a.max(0.0f); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        dx += (a > 0.0f).select(g, 0.0f);
      });
}

Tensor tanh(const Tensor& x) {
  return unary_op(
      "tanh", x, [](ConstArrayMap a, ArrayMap y) { y = a.tanh(); },
      [](ConstArrayMap, ConstArrayMap y, ConstArrayMap g, ArrayMap dx) {
        dx += g * (1.0f - y.square());
      });
}

Tensor sigmoid(const Tensor& x) {
  return unary_op(
      "sigmoid", x, [](ConstArrayMap a, ArrayMap y) { y = a.logistic(); },
      [](ConstArrayMap, ConstArrayMap y, ConstArrayMap g, ArrayMap dx) {
        dx += g * y * (1.0f - y);
      });
}

Tensor silu(const Tensor& x) {
  return unary_op(
      "silu", x, [](ConstArrayMap a, ArrayMap y) { y = a * a.logistic(); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        const Eigen::ArrayXf s = a.logistic();
        dx += g * s * (1.0f + a * (1.0f - s));
      });
}

Tensor gelu(const Tensor& x) {
  return unary_op(
      "gelu", x,
      [](ConstArrayMap a, ArrayMap y) { y = 0.5f * a * (1.0f + (a * float(M_SQRT1_2)).erf()); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        const float inv_sqrt_2pi = 0.5f * float(M_2_SQRTPI) * float(M_SQRT1_2);
        dx += g * (0.5f * (1.0f + (a * float(M_SQRT1_2)).erf()) +
                   a * inv_sqrt_2pi * (-0.5f * a.square()).exp());
      });
}

namespace {
/// max(x, 0) + log(1 + exp(-|x|)): stable for every x and vectorised (Eigen's log1p is scalar).
/// Above torch's threshold of 20 the correction is below float resolution, so it equals x there.
template <class Array>
Eigen::ArrayXf softplus_of(const Array& a) {
  return a.max(0.0f) + ((-a.abs()).exp() + 1.0f).log();
}
}  // namespace

Tensor softplus(const Tensor& x) {
  return unary_op(
      "softplus", x, [](ConstArrayMap a, ArrayMap y) { y = softplus_of(a); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) { dx += g * a.logistic(); });
}

Tensor mish(const Tensor& x) {
  return unary_op(
      "mish", x, [](ConstArrayMap a, ArrayMap y) { y = a * softplus_of(a).tanh(); },
      [](ConstArrayMap a, ConstArrayMap, ConstArrayMap g, ArrayMap dx) {
        const Eigen::ArrayXf t = softplus_of(a).tanh();
        dx += g * (t + a * (1.0f - t.square()) * a.logistic());
      });
}

}  // namespace nn_core
