#include "nn_core/ema.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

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

}  // namespace nn_core
