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

void Module::collect_generators(const std::string& prefix,
                                std::vector<std::pair<std::string, Generator*>>& out) const {
  for (const auto& [name, generator] : generators_) out.emplace_back(prefix + name, generator);
  for (const auto& [name, child] : children_) child->collect_generators(prefix + name + ".", out);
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

Metadata Module::extra_state() const {
  std::vector<std::pair<std::string, Generator*>> generators;
  collect_generators("", generators);
  Metadata result;
  for (const auto& [name, generator] : generators) result.emplace(name, generator->state());
  return result;
}

void Module::load_extra_state(const Metadata& state) {
  std::vector<std::pair<std::string, Generator*>> generators;
  collect_generators("", generators);
  std::string problems;
  std::vector<std::pair<Generator*, Generator>> restored;
  for (const auto& [name, generator] : generators) {
    const auto it = state.find(name);
    if (it == state.end()) {
      problems += "\n  missing key '" + name + "'";
      continue;
    }
    Generator parsed(0);
    try {
      parsed.set_state(it->second);
      restored.emplace_back(generator, parsed);
    } catch (const std::invalid_argument& error) {
      problems += "\n  '" + name + "': " + error.what();
    }
  }
  for (const auto& entry : state) {
    const auto known = std::find_if(generators.begin(), generators.end(),
                                    [&entry](const auto& g) { return g.first == entry.first; });
    if (known == generators.end()) problems += "\n  unexpected key '" + entry.first + "'";
  }
  if (!problems.empty()) throw std::invalid_argument("load_extra_state:" + problems);
  for (auto& [target, value] : restored) *target = value;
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

void Module::register_generator(const std::string& name, Generator* generator) {
  generators_.emplace_back(name, generator);
}

}  // namespace nn_core
