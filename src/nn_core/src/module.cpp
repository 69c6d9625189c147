#include "nn_core/module.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace nn_core {

void Module::collect(const std::string& prefix, bool buffers,
                     std::vector<std::pair<std::string, Tensor>>& out) const {
  for (const auto& [name, tensor] : buffers ? buffers_ : parameters_) {
    out.emplace_back(prefix + name, tensor);
  }
  for (const auto& [name, child] : children_) child->collect(prefix + name + ".", buffers, out);
}

std::vector<Tensor> Module::parameters() const {
  std::vector<Tensor> result;
  for (auto& [name, tensor] : named_parameters()) result.push_back(tensor);
  return result;
}

std::vector<std::pair<std::string, Tensor>> Module::named_parameters() const {
  std::vector<std::pair<std::string, Tensor>> result;
  collect("", false, result);
  return result;
}

std::vector<std::pair<std::string, Tensor>> Module::named_buffers() const {
  std::vector<std::pair<std::string, Tensor>> result;
  collect("", true, result);
  return result;
}

StateDict Module::state_dict() const {
  StateDict result;
  for (auto& [name, tensor] : named_parameters()) result.emplace(name, tensor);
  for (auto& [name, tensor] : named_buffers()) result.emplace(name, tensor);
  return result;
}

void Module::load_state_dict(const StateDict& state) {
  const StateDict own = state_dict();
  std::string problems;
  for (const auto& [name, tensor] : own) {
    const auto it = state.find(name);
    if (it == state.end()) {
      problems += "\n  missing key '" + name + "' (expected shape " + tensor.shape().str() + ")";
    } else if (it->second.shape() != tensor.shape()) {
      problems += "\n  '" + name + "': expected shape " + tensor.shape().str() + ", got " +
                  it->second.shape().str();
    }
  }
  for (const auto& [name, tensor] : state) {
    if (own.find(name) == own.end()) problems += "\n  unexpected key '" + name + "'";
  }
  if (!problems.empty()) throw std::invalid_argument("load_state_dict:" + problems);
  for (const auto& [name, tensor] : own) {
    Tensor target = tensor;
    std::memcpy(target.data(), state.at(name).data(),
                sizeof(float) * static_cast<size_t>(target.numel()));
  }
}

void Module::zero_grad() {
  for (Tensor& p : parameters()) p.zero_grad();
}

void Module::train(bool on) {
  training_ = on;
  for (auto& [name, child] : children_) child->train(on);
}

Tensor Module::register_parameter(const std::string& name, Tensor tensor) {
  tensor.set_requires_grad(true);
  parameters_.emplace_back(name, tensor);
  return tensor;
}

Tensor Module::register_buffer(const std::string& name, Tensor tensor) {
  buffers_.emplace_back(name, tensor);
  return tensor;
}

}  // namespace nn_core
