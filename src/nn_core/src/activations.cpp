#include "nn_core/activations.hpp"

#include <stdexcept>

#include "nn_core/elementwise.hpp"

namespace nn_core {

Tensor ReLU::forward(const Tensor& input) {
  return relu(input);
}
Tensor Tanh::forward(const Tensor& input) {
  return tanh(input);
}
Tensor Sigmoid::forward(const Tensor& input) {
  return sigmoid(input);
}
Tensor GELU::forward(const Tensor& input) {
  return gelu(input);
}
Tensor Mish::forward(const Tensor& input) {
  return mish(input);
}
Tensor SiLU::forward(const Tensor& input) {
  return silu(input);
}

std::shared_ptr<UnaryModule> make_activation(Activation activation) {
  switch (activation) {
    case Activation::kReLU:
      return std::make_shared<ReLU>();
    case Activation::kTanh:
      return std::make_shared<Tanh>();
    case Activation::kSigmoid:
      return std::make_shared<Sigmoid>();
    case Activation::kGELU:
      return std::make_shared<GELU>();
    case Activation::kMish:
      return std::make_shared<Mish>();
    case Activation::kSiLU:
      return std::make_shared<SiLU>();
  }
  throw std::invalid_argument("make_activation: unknown activation");
}

}  // namespace nn_core
