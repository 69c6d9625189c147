#include "nn_core/ema.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>

#include "op_support.hpp"

namespace nn_core {

EMAModel::EMAModel(const Module& model, const EMAOptions& options) : options_(options) {
  if (!(options.inv_gamma > 0.0) || !(options.power > 0.0) ||
      !(options.min_value >= 0.0 && options.min_value <= options.max_value &&
        options.max_value <= 1.0) ||
      options.update_after_step < 0) {
    throw std::invalid_argument(
        "EMAModel: needs inv_gamma > 0, power > 0, 0 <= min_value <= max_value <= 1 and "
        "update_after_step >= 0");
  }
  for (const auto& [name, tensor] : model.state_dict()) averaged_.emplace(name, tensor.detach());
}

double EMAModel::decay_at(int64_t optimization_step) const {
  const int64_t step = std::max<int64_t>(0, optimization_step - options_.update_after_step - 1);
  if (step <= 0) return 0.0;
  const double value =
      1.0 - std::pow(1.0 + static_cast<double>(step) / options_.inv_gamma, -options_.power);
  return std::max(options_.min_value, std::min(value, options_.max_value));
}

void EMAModel::step(const Module& model) {
  const auto parameters = model.named_parameters();
  const auto buffers = model.named_buffers();
  if (parameters.size() + buffers.size() != averaged_.size()) {
    throw std::invalid_argument("EMAModel::step: the model has " +
                                std::to_string(parameters.size() + buffers.size()) +
                                " tensors, the average " + std::to_string(averaged_.size()));
  }
  auto target = [this](const std::string& name, const Tensor& current) -> Tensor& {
    const auto it = averaged_.find(name);
    if (it == averaged_.end() || it->second.shape() != current.shape()) {
      throw std::invalid_argument("EMAModel::step: '" + name + "' " + current.shape().str() +
                                  " does not match the averaged model");
    }
    return it->second;
  };
  decay_ = decay_at(optimization_step_);
  const float keep = static_cast<float>(decay_);
  for (const auto& [name, current] : parameters) {
    Tensor& avg = target(name, current);
    auto a = detail::array(avg.data(), avg.numel());
    const auto c = detail::array(current.data(), current.numel());
    if (current.requires_grad()) {
      a = keep * a + (1.0f - keep) * c;
    } else {
      a = c;
    }
  }
  for (const auto& [name, current] : buffers) {
    Tensor& avg = target(name, current);
    detail::array(avg.data(), avg.numel()) = detail::array(current.data(), current.numel());
  }
  ++optimization_step_;
}

Checkpoint EMAModel::state_dict() const {
  return {averaged_, {{"optimization_step", std::to_string(optimization_step_)}}};
}

void EMAModel::load_state_dict(const Checkpoint& checkpoint) {
  std::string problems;
  for (const auto& [name, tensor] : averaged_) {
    const auto it = checkpoint.tensors.find(name);
    if (it == checkpoint.tensors.end()) {
      problems += "\n  missing tensor '" + name + "' (expected shape " + tensor.shape().str() + ")";
    } else if (it->second.shape() != tensor.shape()) {
      problems += "\n  '" + name + "': expected shape " + tensor.shape().str() + ", got " +
                  it->second.shape().str();
    }
  }
  for (const auto& entry : checkpoint.tensors) {
    if (averaged_.find(entry.first) == averaged_.end()) {
      problems += "\n  unexpected tensor '" + entry.first + "'";
    }
  }
  int64_t step = -1;
  const auto found = checkpoint.metadata.find("optimization_step");
  if (found == checkpoint.metadata.end()) {
    problems += "\n  missing metadata 'optimization_step'";
  } else {
    try {
      size_t used = 0;
      step = std::stoll(found->second, &used);
      if (used != found->second.size()) step = -1;
    } catch (const std::exception&) {
      step = -1;
    }
    if (step < 0) {
      problems += "\n  metadata 'optimization_step' must be a non-negative integer, got '" +
                  found->second + "'";
    }
  }
  if (!problems.empty()) throw std::invalid_argument("EMAModel::load_state_dict:" + problems);
  for (auto& [name, tensor] : averaged_) {
    std::memcpy(tensor.data(), checkpoint.tensors.at(name).data(),
                sizeof(float) * static_cast<size_t>(tensor.numel()));
  }
  optimization_step_ = step;
  decay_ = step > 0 ? decay_at(step - 1) : 0.0;
}

}  // namespace nn_core
