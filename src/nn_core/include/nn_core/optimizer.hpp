#pragma once
// The optimiser base class and parameter groups (torch::optim::Optimizer).

#include <optional>
#include <vector>

#include "nn_core/state_dict.hpp"
#include "nn_core/tensor.hpp"

namespace nn_core {

/// Parameters that share hyperparameters; unset options take the optimiser's defaults.
/// Typical use: decay weights, not biases and LayerNorm gains (`weight_decay = 0.0`).
struct ParamGroup {
  std::vector<Tensor> params;
  std::optional<double> lr;
  std::optional<double> weight_decay;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;

  /// Updates every parameter that has a gradient; parameters without one are skipped.
  virtual void step() = 0;
  /// Drops the gradients of all parameters (set_to_none).
  void zero_grad();

  size_t num_groups() const { return groups_.size(); }
  const std::vector<Tensor>& group_params(size_t group) const { return groups_.at(group).params; }
  double lr(size_t group = 0) const { return groups_.at(group).lr; }
  /// The learning rate each group was created with; schedules scale it.
  double initial_lr(size_t group = 0) const { return groups_.at(group).initial_lr; }
  double weight_decay(size_t group = 0) const { return groups_.at(group).weight_decay; }
  void set_lr(size_t group, double lr) { groups_.at(group).lr = lr; }
  /// Sets the same learning rate on every group.
  void set_lr(double lr);

  /// Moment buffers as tensors ("state.<k>.<name>", k counting parameters across groups) and step
  /// counts and learning rates as metadata, ready for save_safetensors.
  Checkpoint state_dict() const;
  /// Restores what state_dict() produced for an optimiser over the same parameter shapes; throws
  /// std::invalid_argument naming the offending key otherwise.
  void load_state_dict(const Checkpoint& checkpoint);

 protected:
  struct Group {
    std::vector<Tensor> params;
    double lr;
    double initial_lr;
    double weight_decay;
  };
  /// Per-parameter state: a step count and named buffers shaped like the parameter.
  struct ParamState {
    int64_t step = 0;
    std::vector<FloatBuffer> buffers;
  };

  /// `buffer_names` are the per-parameter buffers the subclass keeps, in ParamState order.
  Optimizer(const std::vector<ParamGroup>& groups, double default_lr, double default_weight_decay,
            std::vector<std::string> buffer_names, const char* name);

  /// The state of parameter k (flat index across groups), buffers zero-filled on first use.
  ParamState& state_for(size_t flat_index, int64_t numel);

  std::vector<Group> groups_;

 private:
  std::vector<std::string> buffer_names_;
  std::vector<ParamState> states_;
  const char* name_;
};

}  // namespace nn_core
