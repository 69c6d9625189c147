#pragma once
// The fully connected layer y = x W^T + b (torch::nn::Linear).

#include "nn_core/generator.hpp"
#include "nn_core/module.hpp"

namespace nn_core {

class Linear : public UnaryModule {
 public:
  /// Weight (out, in) and bias (out) drawn as PyTorch does: uniform(-1/sqrt(in), 1/sqrt(in)).
  Linear(int64_t in_features, int64_t out_features, Generator& generator, bool bias = true);

  /// (..., in) -> (..., out).
  Tensor forward(const Tensor& input) override;

  int64_t in_features() const { return weight.size(1); }
  int64_t out_features() const { return weight.size(0); }

  Tensor weight;  // (out, in), named "weight"
  Tensor bias;    // (out), named "bias"; undefined without bias
};

}  // namespace nn_core
