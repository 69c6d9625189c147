#pragma once
// The gym-like environment: reset(seed) -> observation, step(action) -> {observation, reward,
// terminated, truncated, info}, with the bounds of both spaces and input validation that leaves
// the state untouched on bad input.
#include <memory>

#include "assistive_sim/task.hpp"
#include "assistive_sim/task_registry.hpp"

namespace assistive_sim {

struct EnvConfig {
  int max_steps = 200;               // Assistive Gym: done = iteration >= 200
  bool terminate_on_success = true;  // the paper; false: only the time limit ends (the original)
};

struct StepResult {
  Eigen::VectorXd observation;  // (observation_size)
  double reward = 0.0;
  bool terminated = false;  // success ended the episode (terminate_on_success only)
  bool truncated = false;   // the time limit ended it
  StepInfo info;
};

/// Per-dimension bounds (gym Box).
struct Bounds {
  Eigen::VectorXd low, high;
};

class Env {
 public:
  Env(std::unique_ptr<Task> task, const EnvConfig& config = {});
  /// An env of the registered task `task_name` (throws std::invalid_argument if unknown).
  static Env make(const std::string& task_name, const EnvConfig& config = {});

  const std::string& task_name() const { return task_->name(); }
  int observation_size() const { return task_->observation_size(); }
  int action_size() const { return task_->action_size(); }
  Bounds observation_bounds() const;  // (-1e9, 1e9) as Assistive Gym
  Bounds action_bounds() const;       // (-1, 1); larger actions are clipped
  const EnvConfig& config() const { return config_; }
  int elapsed_steps() const { return steps_; }
  /// The task, read-only (its scene_view() for rendering and recording).
  const Task& task() const { return *task_; }

  Eigen::VectorXd reset(std::uint64_t seed);
  void reset(std::uint64_t seed, Eigen::VectorXd& observation);
  /// Throws std::invalid_argument on a wrong size or a non-finite entry, std::logic_error before
  /// reset() or after the episode ended; in both cases the env is unchanged.
  StepResult step(const Eigen::VectorXd& action);
  void step(const Eigen::VectorXd& action, StepResult& result);

 private:
  std::unique_ptr<Task> task_;
  EnvConfig config_;
  int steps_ = 0;
  bool running_ = false;
};

}  // namespace assistive_sim
