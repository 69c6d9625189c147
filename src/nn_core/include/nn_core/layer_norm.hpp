#pragma once
// Layer normalisation over the last axis: the functional op and the module (torch::nn::LayerNorm).

#include "nn_core/module.hpp"

namespace nn_core {

/// (x - mean) / sqrt(var + eps) * weight + bias over the last axis (biased variance, as torch).
/// weight and bias have shape (last dim) or are undefined (no affine part). One fused op.
Tensor layer_norm(const Tensor& x, const Tensor& weight, const Tensor& bias, float eps = 1e-5f);

class LayerNorm : public UnaryModule {
 public:
  /// weight "weight" = ones(dim), bias "bias" = zeros(dim), as torch initialises them.
  explicit LayerNorm(int64_t dim, float eps = 1e-5f);
  Tensor forward(const Tensor& input) override;

  Tensor weight;
  Tensor bias;

 private:
  float eps_;
};

}  // namespace nn_core
