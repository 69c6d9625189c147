#pragma once
// Activation functions as modules, for Sequential (torch::nn::ReLU and friends).

#include <memory>

#include "nn_core/module.hpp"

namespace nn_core {

enum class Activation { kReLU, kTanh, kSigmoid, kGELU, kMish, kSiLU };

class ReLU : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};
class Tanh : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};
class Sigmoid : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};
class GELU : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};
class Mish : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};
class SiLU : public UnaryModule {
 public:
  Tensor forward(const Tensor& input) override;
};

std::shared_ptr<UnaryModule> make_activation(Activation activation);

}  // namespace nn_core
