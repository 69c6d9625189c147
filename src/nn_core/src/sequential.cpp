#include "nn_core/sequential.hpp"

#include <stdexcept>
#include <string>

#include "nn_core/linear.hpp"

namespace nn_core {

Sequential& Sequential::push_back(std::shared_ptr<UnaryModule> module) {
  if (module == nullptr) throw std::invalid_argument("Sequential::push_back: module is null");
  register_module(std::to_string(modules_.size()), module);
  modules_.push_back(std::move(module));
  return *this;
}

Tensor Sequential::forward(const Tensor& input) {
  Tensor x = input;
  for (const auto& module : modules_) x = module->forward(x);
  return x;
}

std::shared_ptr<Sequential> make_mlp(const MlpOptions& options, Generator& generator) {
  if (options.in_features <= 0 || options.out_features <= 0) {
    throw std::invalid_argument("make_mlp: in_features and out_features must be > 0, got " +
                                std::to_string(options.in_features) + " and " +
                                std::to_string(options.out_features));
  }
  auto mlp = std::make_shared<Sequential>();
  int64_t width = options.in_features;
  for (size_t i = 0; i < options.hidden.size(); ++i) {
    if (options.hidden[i] <= 0) {
      throw std::invalid_argument("make_mlp: hidden[" + std::to_string(i) + "] must be > 0, got " +
                                  std::to_string(options.hidden[i]));
    }
    mlp->push_back(std::make_shared<Linear>(width, options.hidden[i], generator));
    mlp->push_back(make_activation(options.activation));
    width = options.hidden[i];
  }
  mlp->push_back(std::make_shared<Linear>(width, options.out_features, generator));
  return mlp;
}

}  // namespace nn_core
