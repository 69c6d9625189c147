#pragma once
// A scripted Drinking policy that proves the task is solvable: from the observation alone it
// carries the cup upright to a point in front of and below the mouth, then tilts its axis toward
// the face while holding the rim's lowest point (where the water leaves) at the mouth, by damped
// least-squares steps on jaco_model's Jacobian (tool_ik_step.hpp). The cup is round, so its spin
// about its own axis is left free: that freedom keeps the wrist off its joint limit at the steep
// pouring tilts.
#include <jaco_model/data.hpp>
#include <memory>

#include "assistive_sim/drinking_task.hpp"
#include "assistive_sim/scripted_controller.hpp"

namespace assistive_sim {

struct ScriptedDrinkingConfig {
  double approach_distance = 0.07;  // m, cup top centre in front of the mouth along the face normal
  double approach_below = 0.02;     // m, and this far below it
  double switch_distance = 0.02;    // m, to the approach point before tilting
  double lip_offset = 0.01;         // m, lip held this far in front of the mouth while pouring
  double tilt_rate = 0.03;          // rad per step
  double max_tilt = 1.6;            // rad from upright
  double max_tilt_lead = 0.1;       // rad, the wanted axis leads the cup's by at most this
  double max_step = 0.05;           // m, largest Cartesian correction asked per step
  double damping = 0.05;            // DLS damping lambda
  double motor_response = 0.1;      // share of a target delta reached per step (§1.3, Drinking)
};

class ScriptedDrinkingController final : public ScriptedController {
 public:
  explicit ScriptedDrinkingController(std::shared_ptr<const DrinkingAssets> assets,
                                      const ScriptedDrinkingConfig& config = {});
  /// Starts an episode (forgets the phase, the tilt and the reference axis).
  void reset() override;
  /// The 7-d action for a 25-d Drinking observation.
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  std::shared_ptr<const DrinkingAssets> assets_;
  ScriptedDrinkingConfig config_;
  jaco_model::Data data_;
  Eigen::VectorXd q_;  // (nq)
  bool pouring_ = false;
  double tilt_ = 0.0;
  bool has_reference_ = false;
  Eigen::Vector3d reference_axis_ = Eigen::Vector3d::UnitZ();  // cup axis at the first step
};

}  // namespace assistive_sim
