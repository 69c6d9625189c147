#include "assistive_sim/task_registry.hpp"

#include <stdexcept>

#include "assistive_sim/arm_manipulation_task.hpp"
#include "assistive_sim/bed_bathing_task.hpp"
#include "assistive_sim/drinking_task.hpp"
#include "assistive_sim/feeding_task.hpp"

namespace assistive_sim {

std::vector<std::string> registered_tasks() {
  return {"feeding", "drinking", "arm_manipulation", "bed_bathing"};
}

TaskFactory task_factory(const std::string& name) {
  if (name == "feeding") {
    std::shared_ptr<const FeedingAssets> assets = FeedingAssets::load();
    return [assets] { return std::make_unique<FeedingTask>(assets); };
  }
  if (name == "drinking") {
    std::shared_ptr<const DrinkingAssets> assets = DrinkingAssets::load();
    return [assets] { return std::make_unique<DrinkingTask>(assets); };
  }
  if (name == "arm_manipulation") {
    std::shared_ptr<const ArmManipulationAssets> assets = ArmManipulationAssets::load();
    return [assets] { return std::make_unique<ArmManipulationTask>(assets); };
  }
  if (name == "bed_bathing") {
    std::shared_ptr<const BedBathingAssets> assets = BedBathingAssets::load();
    return [assets] { return std::make_unique<BedBathingTask>(assets); };
  }
  std::string known;
  for (const std::string& task : registered_tasks()) known += (known.empty() ? "" : ", ") + task;
  throw std::invalid_argument("unknown task '" + name + "' (registered: " + known + ")");
}

}  // namespace assistive_sim
