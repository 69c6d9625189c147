#pragma once
// The scripted policies that prove a task solvable from its observation alone, behind one
// interface, and a registry that pairs each with its task (assistive_sim_rollout --policy
// scripted).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "assistive_sim/task.hpp"

namespace assistive_sim {

class ScriptedController {
 public:
  virtual ~ScriptedController() = default;
  /// Starts an episode (forgets the phase and any reference taken from the first observation).
  virtual void reset() = 0;
  /// The action for the task's observation; throws std::invalid_argument on a wrong size.
  virtual Eigen::VectorXd act(const Eigen::VectorXd& observation) = 0;
};

/// A task and its scripted controller, sharing the task's read-only descriptions.
struct ScriptedTask {
  std::unique_ptr<Task> task;
  std::unique_ptr<ScriptedController> controller;
};

/// Names accepted by make_scripted_task(): the tasks that have a scripted controller.
std::vector<std::string> scripted_tasks();

/// Throws std::invalid_argument naming the tasks that have one if `name` has none.
ScriptedTask make_scripted_task(const std::string& name);

}  // namespace assistive_sim
