#pragma once
// A scripted Arm Manipulation policy that proves the task is solvable: from the observation alone
// it slides the scooper, open side up, under the limp forearm just past the elbow (first beside the
// forearm on the robot's side, then down, then across under it), lifts the arm, and carries it to
// above the waist, by damped least-squares steps on jaco_model's Jacobian (tool_ik_step.hpp). The
// scoop points away from the robot's base throughout, its yaw about the vertical left free to keep
// the reach. An approach that presses on the person moves on to its next phase instead of pushing.
#include <jaco_model/data.hpp>
#include <memory>

#include "assistive_sim/arm_manipulation_task.hpp"
#include "assistive_sim/scripted_controller.hpp"

namespace assistive_sim {

struct ScriptedArmManipulationConfig {
  double forearm_fraction = 0.1;    // the scooped point, this share of the way from elbow to wrist
  double beside = 0.1;              // m, first approach point this far toward the robot's base
  double below = 0.06;              // m, the scoop's centre under the scooped point before lifting
  double lift = 0.1;                // m, raised this far above the scooped point
  double lifted_share = 0.6;        // carry once the scoop has risen this share of `lift`
  double carry_above_waist = 0.12;  // m, then carried to this far above the waist
  // Last episode step of each phase (Arm Manipulation episodes have 200): a phase also ends when
  // its point is reached (within `reached`), the lift when the scoop has risen.
  int beside_until = 50;
  int down_until = 90;
  int under_until = 120;
  int lift_until = 150;
  // N, force on the person (observation) that ends the approach beside and below the arm early:
  // a blocked approach presses on, 100 N and more, until its last step.
  double approach_force_limit = 20.0;
  double reached_beside = 0.04;  // m
  double reached = 0.03;         // m, the point below the arm and the one under it
  double max_step = 0.05;        // m, largest Cartesian correction asked per step
  double max_step_under = 0.03;  // m, the same while sliding under the forearm
  double max_turn = 0.3;         // rad, largest rotation asked per step
  double damping = 0.05;         // DLS damping lambda
  double motor_response = 0.5;   // share of a target delta asked of the weak, scooper-laden arm
};

class ScriptedArmManipulationController final : public ScriptedController {
 public:
  explicit ScriptedArmManipulationController(std::shared_ptr<const ArmManipulationAssets> assets,
                                             const ScriptedArmManipulationConfig& config = {});
  /// Starts an episode (back to the first phase and step 0).
  void reset() override;
  /// The 7-d action for a 31-d Arm Manipulation observation.
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  enum class Phase { kBeside, kDown, kUnder, kLift, kCarry };

  std::shared_ptr<const ArmManipulationAssets> assets_;
  ScriptedArmManipulationConfig config_;
  jaco_model::Data data_;
  Eigen::VectorXd q_;  // (nq)
  Phase phase_ = Phase::kBeside;
  int step_ = 0;
};

}  // namespace assistive_sim
