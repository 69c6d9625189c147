#pragma once
// Learning-rate schedules: a factor of the optimiser's initial learning rate per step.

#include <cstdint>

#include "nn_core/optimizer.hpp"

namespace nn_core {

class LRSchedule {
 public:
  virtual ~LRSchedule() = default;
  /// The multiplier of each group's initial learning rate at `step` (0-based).
  virtual double factor(int64_t step) const = 0;
  /// Sets every group's lr to initial_lr * factor(step).
  void apply(Optimizer& optimizer, int64_t step) const;
};

/// Always 1.
class ConstantSchedule : public LRSchedule {
 public:
  double factor(int64_t step) const override;
};

/// 1 - step / total_steps, floored at end_factor: CleanRL's PPO annealing
/// (frac = 1 - (update - 1) / num_updates, with step = update - 1).
class LinearDecaySchedule : public LRSchedule {
 public:
  /// Throws std::invalid_argument unless total_steps > 0 and 0 <= end_factor <= 1.
  explicit LinearDecaySchedule(int64_t total_steps, double end_factor = 0.0);
  double factor(int64_t step) const override;

 private:
  int64_t total_steps_;
  double end_factor_;
};

/// Linear warm-up from 0 over warmup_steps, then half a cosine down to 0 at total_steps: the
/// diffusers get_cosine_schedule_with_warmup that Diffusion Policy uses.
class CosineWarmupSchedule : public LRSchedule {
 public:
  /// Throws std::invalid_argument unless 0 <= warmup_steps <= total_steps and total_steps > 0.
  CosineWarmupSchedule(int64_t warmup_steps, int64_t total_steps);
  double factor(int64_t step) const override;

 private:
  int64_t warmup_steps_;
  int64_t total_steps_;
};

}  // namespace nn_core
