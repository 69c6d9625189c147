#include "nn_core/layer_norm.hpp"

#include <cmath>
#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

Tensor layer_norm(const Tensor& x, const Tensor& weight, const Tensor& bias, float eps) {
  detail::require_defined("layer_norm", x);
  if (x.dim() < 1) detail::throw_shape_error("layer_norm", "needs rank >= 1", x.shape());
  const int64_t n = x.shape().back();
  const bool affine = weight.defined();
  if (affine != bias.defined() ||
      (affine && (weight.shape() != Shape{n} || bias.shape() != Shape{n}))) {
    throw std::invalid_argument("layer_norm: weight and bias must both be [" + std::to_string(n) +
                                "] or both undefined, got " +
                                (weight.defined() ? weight.shape().str() : "none") + " and " +
                                (bias.defined() ? bias.shape().str() : "none"));
  }
  const int64_t rows = n == 0 ? 0 : x.numel() / n;
  Tensor out = detail::empty_like_shape(x.shape());
  // Saved for backward: the normalised input and 1/std per row.
  auto normalized = std::make_shared<FloatBuffer>(static_cast<size_t>(x.numel()));
  auto rstd = std::make_shared<FloatBuffer>(static_cast<size_t>(rows));
  for (int64_t r = 0; r < rows; ++r) {
    const auto xr = detail::array(x.data() + r * n, n);
    const float mean = xr.mean();
    const float var = (xr - mean).square().mean();
    const float inv = 1.0f / std::sqrt(var + eps);
    (*rstd)[r] = inv;
    auto xhat = detail::array(normalized->data() + r * n, n);
    xhat = (xr - mean) * inv;
    auto y = detail::array(out.data() + r * n, n);
    if (affine) {
      y = xhat * detail::array(weight.data(), n) + detail::array(bias.data(), n);
    } else {
      y = xhat;
    }
  }
  auto backward = [rows, n, affine, normalized, rstd](TensorImpl& output, const auto& inputs) {
    float* gx = detail::grad_target(*inputs[0]);
    float* gw = affine ? detail::grad_target(*inputs[1]) : nullptr;
    float* gb = affine ? detail::grad_target(*inputs[2]) : nullptr;
    Eigen::ArrayXf gxhat(n);
    for (int64_t r = 0; r < rows; ++r) {
      const auto g = detail::array(static_cast<const float*>(output.grad.data()) + r * n, n);
      const auto xhat = detail::array(static_cast<const float*>(normalized->data()) + r * n, n);
      if (gw != nullptr) detail::array(gw, n) += g * xhat;
      if (gb != nullptr) detail::array(gb, n) += g;
      if (gx == nullptr) continue;
      if (affine) {
        gxhat = g * detail::array(static_cast<const float*>(inputs[1]->data.data()), n);
      } else {
        gxhat = g;
      }
      const float mean_g = gxhat.mean();
      const float mean_gx = (gxhat * xhat).mean();
      detail::array(gx + r * n, n) += (*rstd)[r] * (gxhat - mean_g - xhat * mean_gx);
    }
  };
  if (affine) {
    detail::record(out, backward, x, weight, bias);
  } else {
    detail::record(out, backward, x);
  }
  return out;
}

LayerNorm::LayerNorm(int64_t dim, float eps) : eps_(eps) {
  if (dim <= 0)
    throw std::invalid_argument("LayerNorm: dim must be > 0, got " + std::to_string(dim));
  weight = register_parameter("weight", Tensor::ones(Shape{dim}));
  bias = register_parameter("bias", Tensor::zeros(Shape{dim}));
}

Tensor LayerNorm::forward(const Tensor& input) {
  return layer_norm(input, weight, bias, eps_);
}

}  // namespace nn_core
