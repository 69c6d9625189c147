#pragma once
// A chain of unary modules (torch::nn::Sequential) and the MLP built from it.

#include <memory>
#include <vector>

#include "nn_core/activations.hpp"
#include "nn_core/generator.hpp"
#include "nn_core/module.hpp"

namespace nn_core {

/// Applies its modules in order. Module i is registered as "i", so parameters are named
/// "0.weight", "2.bias", ... exactly as torch.nn.Sequential names them.
class Sequential : public UnaryModule {
 public:
  Sequential() = default;
  Sequential& push_back(std::shared_ptr<UnaryModule> module);
  Tensor forward(const Tensor& input) override;
  size_t size() const { return modules_.size(); }
  const std::shared_ptr<UnaryModule>& operator[](size_t index) const { return modules_.at(index); }

 private:
  std::vector<std::shared_ptr<UnaryModule>> modules_;
};

struct MlpOptions {
  int64_t in_features = 0;
  std::vector<int64_t> hidden;  // widths of the hidden layers, e.g. {64, 64}
  int64_t out_features = 0;
  Activation activation = Activation::kReLU;  // after every hidden layer, not after the output
};

/// Linear(in, h0), act, Linear(h0, h1), act, ..., Linear(h_last, out): the Linear layers sit at
/// even indices. Throws std::invalid_argument for non-positive sizes.
std::shared_ptr<Sequential> make_mlp(const MlpOptions& options, Generator& generator);

}  // namespace nn_core
