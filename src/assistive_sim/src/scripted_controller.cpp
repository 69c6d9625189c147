#include "assistive_sim/scripted_controller.hpp"

#include <stdexcept>

#include "assistive_sim/scripted_arm_manipulation_controller.hpp"
#include "assistive_sim/scripted_bed_bathing_controller.hpp"
#include "assistive_sim/scripted_drinking_controller.hpp"
#include "assistive_sim/scripted_feeding_controller.hpp"

namespace assistive_sim {

std::vector<std::string> scripted_tasks() {
  return {"feeding", "drinking", "bed_bathing", "arm_manipulation"};
}

ScriptedTask make_scripted_task(const std::string& name) {
  ScriptedTask scripted;
  if (name == "feeding") {
    const std::shared_ptr<const FeedingAssets> assets = FeedingAssets::load();
    scripted.task = std::make_unique<FeedingTask>(assets);
    scripted.controller = std::make_unique<ScriptedFeedingController>(assets);
    return scripted;
  }
  if (name == "drinking") {
    const std::shared_ptr<const DrinkingAssets> assets = DrinkingAssets::load();
    scripted.task = std::make_unique<DrinkingTask>(assets);
    scripted.controller = std::make_unique<ScriptedDrinkingController>(assets);
    return scripted;
  }
  if (name == "arm_manipulation") {
    const std::shared_ptr<const ArmManipulationAssets> assets = ArmManipulationAssets::load();
    scripted.task = std::make_unique<ArmManipulationTask>(assets);
    scripted.controller = std::make_unique<ScriptedArmManipulationController>(assets);
    return scripted;
  }
  if (name == "bed_bathing") {
    const std::shared_ptr<const BedBathingAssets> assets = BedBathingAssets::load();
    scripted.task = std::make_unique<BedBathingTask>(assets);
    scripted.controller = std::make_unique<ScriptedBedBathingController>(assets);
    return scripted;
  }
  std::string known;
  for (const std::string& task : scripted_tasks()) known += (known.empty() ? "" : ", ") + task;
  throw std::invalid_argument("no scripted controller for task '" + name + "' (scripted: " + known +
                              ")");
}

}  // namespace assistive_sim
