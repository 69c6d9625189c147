#pragma once
// Tasks by name. A factory loads the task's shared read-only descriptions (robot, human, props)
// once; every task it makes shares them, so N envs cost N states, not N descriptions.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "assistive_sim/task.hpp"

namespace assistive_sim {

using TaskFactory = std::function<std::unique_ptr<Task>()>;

/// Names accepted by task_factory(), e.g. "feeding".
std::vector<std::string> registered_tasks();

/// Throws std::invalid_argument naming the registered tasks if `name` is unknown.
TaskFactory task_factory(const std::string& name);

}  // namespace assistive_sim
