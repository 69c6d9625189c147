#include "nn_core/linear.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "nn_core/init.hpp"
#include "nn_core/matmul.hpp"

namespace nn_core {

Linear::Linear(int64_t in_features, int64_t out_features, Generator& generator, bool bias) {
  if (in_features <= 0 || out_features <= 0) {
    throw std::invalid_argument("Linear: in_features and out_features must be > 0, got " +
                                std::to_string(in_features) + " and " +
                                std::to_string(out_features));
  }
  // torch.nn.Linear.reset_parameters: kaiming_uniform(a=sqrt(5)) and the bias bound, both
  // 1/sqrt(fan_in).
  const float bound = 1.0f / std::sqrt(static_cast<float>(in_features));
  weight = register_parameter("weight", Tensor::empty(Shape{out_features, in_features}));
  init::uniform_(weight, -bound, bound, generator);
  if (bias) {
    this->bias = register_parameter("bias", Tensor::empty(Shape{out_features}));
    init::uniform_(this->bias, -bound, bound, generator);
  }
}

Tensor Linear::forward(const Tensor& input) {
  return linear(input, weight, bias);
}

}  // namespace nn_core
