#pragma once
// The episodic environment seen by the evaluation runner: gym-like, seeded, with risk signals.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>

#include "assistive_sim/scene_view.hpp"

namespace eval {

/// What one environment step reports.
struct StepOutcome {
  Eigen::VectorXd observation;  // (obs_dim) observation after the step
  double reward = 0.0;
  bool terminated = false;      // the task ended (success, or a terminal failure)
  bool truncated = false;       // the time limit ended the episode
  bool success = false;         // the task's binary success predicate after this step
  double force_on_human = 0.0;  // N, contact normal force of robot and tool on the human
  std::map<std::string, double> task_counters;  // cumulative task measures, e.g. food_spilled
  std::map<std::string, double> reward_terms;   // the weighted terms that make up the reward
};

/// A seeded episodic environment. The same seed gives the same initial state.
class Environment {
 public:
  virtual ~Environment() = default;
  /// Starts an episode from the initial state drawn with `seed`; returns the first observation.
  virtual Eigen::VectorXd reset(std::uint64_t seed) = 0;
  /// Applies `action` for one control step.
  virtual StepOutcome step(const Eigen::VectorXd& action) = 0;
  /// The current scene for rendering and recording; the default (no world) does not render.
  virtual assistive_sim::SceneView scene_view() const { return {}; }
};

}  // namespace eval
