#pragma once
// Exponential moving average of a model's parameters with Diffusion Policy's power-law decay
// (diffusion_policy/model/diffusion/ema_model.py, EMAModel).

#include "nn_core/module.hpp"
#include "nn_core/state_dict.hpp"

namespace nn_core {

struct EMAOptions {
  int64_t update_after_step = 0;  // Diffusion Policy config
  double inv_gamma = 1.0;         // Diffusion Policy config
  double power = 0.75;            // Diffusion Policy config (the class default is 2/3)
  double min_value = 0.0;         // Diffusion Policy config
  double max_value = 0.9999;      // Diffusion Policy config
};

/// Keeps averaged copies of a model's parameters and buffers, by name. After each optimiser step
/// call step(model): averaged = decay * averaged + (1 - decay) * current for parameters, and a
/// plain copy for buffers.
class EMAModel {
 public:
  /// Starts the average at the model's current values. Throws std::invalid_argument on bad options.
  explicit EMAModel(const Module& model, const EMAOptions& options = {});

  /// decay(k) = clamp(1 - (1 + s / inv_gamma)^-power, min_value, max_value) with
  /// s = k - update_after_step - 1, and 0 when s <= 0.
  double decay_at(int64_t optimization_step) const;
  /// Folds the model's current values in with decay_at(optimization_step()), then counts a step.
  /// Throws std::invalid_argument if the model's names or shapes differ from the averaged ones.
  void step(const Module& model);

  int64_t optimization_step() const { return optimization_step_; }
  /// The decay used by the last step (0 before the first).
  double decay() const { return decay_; }
  const StateDict& averaged() const { return averaged_; }
  /// Loads the averaged values into a model of the same architecture (e.g. for evaluation).
  void copy_to(Module& model) const { model.load_state_dict(averaged_); }

  /// The averaged tensors (handles, by name) and metadata "optimization_step", ready for
  /// save_safetensors: what an exact resume needs.
  Checkpoint state_dict() const;
  /// Restores what state_dict() produced for the same architecture, so step() continues with the
  /// saved update count. Throws std::invalid_argument naming every missing, unexpected or
  /// mis-shaped tensor and a missing or malformed step; on error nothing is modified.
  void load_state_dict(const Checkpoint& checkpoint);

 private:
  EMAOptions options_;
  StateDict averaged_;
  int64_t optimization_step_ = 0;
  double decay_ = 0.0;
};

}  // namespace nn_core
