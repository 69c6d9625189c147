#include "nn_core/lr_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nn_core {

void LRSchedule::apply(Optimizer& optimizer, int64_t step) const {
  const double f = factor(step);
  for (size_t g = 0; g < optimizer.num_groups(); ++g) {
    optimizer.set_lr(g, optimizer.initial_lr(g) * f);
  }
}

double ConstantSchedule::factor(int64_t) const {
  return 1.0;
}

LinearDecaySchedule::LinearDecaySchedule(int64_t total_steps, double end_factor)
    : total_steps_(total_steps), end_factor_(end_factor) {
  if (total_steps <= 0 || !(end_factor >= 0.0 && end_factor <= 1.0)) {
    throw std::invalid_argument(
        "LinearDecaySchedule: needs total_steps > 0 and end_factor in "
        "[0, 1], got " +
        std::to_string(total_steps) + " and " + std::to_string(end_factor));
  }
}

double LinearDecaySchedule::factor(int64_t step) const {
  return std::max(end_factor_, 1.0 - static_cast<double>(step) / static_cast<double>(total_steps_));
}

CosineWarmupSchedule::CosineWarmupSchedule(int64_t warmup_steps, int64_t total_steps)
    : warmup_steps_(warmup_steps), total_steps_(total_steps) {
  if (total_steps <= 0 || warmup_steps < 0 || warmup_steps > total_steps) {
    throw std::invalid_argument(
        "CosineWarmupSchedule: needs 0 <= warmup_steps <= total_steps "
        "and total_steps > 0, got " +
        std::to_string(warmup_steps) + " and " + std::to_string(total_steps));
  }
}

double CosineWarmupSchedule::factor(int64_t step) const {
  if (step < warmup_steps_) {
    return static_cast<double>(step) / static_cast<double>(std::max<int64_t>(1, warmup_steps_));
  }
  const double progress = static_cast<double>(step - warmup_steps_) /
                          static_cast<double>(std::max<int64_t>(1, total_steps_ - warmup_steps_));
  // diffusers: num_cycles = 0.5, i.e. cos(pi * progress)
  return std::max(0.0, 0.5 * (1.0 + std::cos(M_PI * progress)));
}

}  // namespace nn_core
