#pragma once
// What one assistive task defines: its scene and reset, how an action moves the robot, the
// observation, the reward (with each term reported) and the success predicate. Env adds the
// episode bookkeeping (time limit, termination flag, input validation) on top.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "assistive_sim/scene_view.hpp"

namespace assistive_sim {

/// One weighted reward term; the terms of a step sum to its reward.
struct RewardTerm {
  const char* name = "";
  double value = 0.0;
};

/// One of a task's own counts so far this episode (e.g. food spilled), for reports.
struct TaskCounter {
  const char* name = "";
  double value = 0.0;
};

/// Task measures reported with every step.
struct StepInfo {
  bool success = false;         // the task's success predicate (monotone within an episode)
  double force_on_human = 0.0;  // N, contact normal force of robot and tool on the human
  std::vector<RewardTerm> reward_terms;  // weighted terms of this step's reward
  // The task's counts so far this episode, the same names every step: Feeding food_in_mouth and
  // food_spilled (particles); Drinking water_in_mouth and water_spilled, and water_in_cup (the
  // particles in the cup at this step); Bed Bathing targets_cleaned and targets (all of the
  // episode's); Arm Manipulation best_score (m, the best -|elbow - stomach| - |wrist - waist| so
  // far; success at >= -0.7).
  std::vector<TaskCounter> counters;

  double term(const std::string& name) const;     // throws std::invalid_argument if absent
  double counter(const std::string& name) const;  // throws std::invalid_argument if absent
};

class Task {
 public:
  virtual ~Task() = default;
  virtual const std::string& name() const = 0;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  /// Starts an episode drawn from `seed` alone; writes the first observation.
  virtual void reset(std::uint64_t seed, Eigen::VectorXd& observation) = 0;
  /// One control step with a finite action of action_size() entries (not yet clipped); writes the
  /// observation and info, returns the reward.
  virtual double step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                      StepInfo& info) = 0;
  /// The scene for rendering and episode recording (valid after reset() until the next reset):
  /// the world, the category of each collider entity and the task's markers. The default (no
  /// world) means the task does not render; README "Rendering a task" shows an override.
  virtual SceneView scene_view() const { return {}; }
};

}  // namespace assistive_sim
