#include "assistive_sim/scripted_arm_manipulation_controller.hpp"

#include <algorithm>

#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {

ScriptedArmManipulationController::ScriptedArmManipulationController(
    std::shared_ptr<const ArmManipulationAssets> assets,
    const ScriptedArmManipulationConfig& config)
    : assets_(std::move(assets)),
      config_(config),
      data_(assets_->robot.kinematics),
      q_(assets_->robot.nominal_kinematics_q()) {}

void ScriptedArmManipulationController::reset() {
  phase_ = Phase::kBeside;
  step_ = 0;
}

Eigen::VectorXd ScriptedArmManipulationController::act(const Eigen::VectorXd& observation) {
  using Obs = ArmManipulationObservation;
  const RobotRig& rig = assets_->robot;
  const jaco_model::Matrix6Xd& jacobian =
      tool_jacobian_at_observation(rig, observation, JointsInObservation{Obs::kSize, Obs::kJoints},
                                   "ScriptedArmManipulationController", q_, data_);
  const Eigen::Isometry3d& tool = data_.frame_poses[rig.tool_frame];
  // Everything in the robot base frame.
  const Eigen::Vector3d up = rig.base.linear().transpose() * Eigen::Vector3d::UnitZ();
  auto horizontal = [&up](const Eigen::Vector3d& v) { return v - v.dot(up) * up; };
  const Eigen::Vector3d elbow = observation.segment<3>(Obs::kElbow);
  const Eigen::Vector3d wrist = observation.segment<3>(Obs::kWrist);
  const Eigen::Vector3d waist = observation.segment<3>(Obs::kWaist);
  const Eigen::Vector3d scooped = elbow + config_.forearm_fraction * (wrist - elbow);
  const Eigen::Vector3d outward = horizontal(scooped).normalized();  // away from the base
  const Eigen::Vector3d centre = tool * props::scooper_bowl_centre();
  const bool pressing = observation[Obs::kForceOnHuman] > config_.approach_force_limit;

  const Eigen::Vector3d beside = scooped - config_.beside * outward;
  const Eigen::Vector3d under = scooped - config_.below * up;
  Eigen::Vector3d target;
  switch (phase_) {
    case Phase::kBeside:
      target = beside;
      if ((centre - target).norm() < config_.reached_beside || step_ > config_.beside_until ||
          pressing) {
        phase_ = Phase::kDown;
      }
      break;
    case Phase::kDown:
      target = beside - config_.below * up;
      if ((centre - target).norm() < config_.reached || step_ > config_.down_until || pressing) {
        phase_ = Phase::kUnder;
      }
      break;
    case Phase::kUnder:
      target = under;
      if ((centre - target).norm() < config_.reached || step_ > config_.under_until) {
        phase_ = Phase::kLift;
      }
      break;
    case Phase::kLift:
      target = scooped + config_.lift * up;
      if ((centre - scooped).dot(up) > config_.lifted_share * config_.lift ||
          step_ > config_.lift_until) {
        phase_ = Phase::kCarry;
      }
      break;
    case Phase::kCarry:
      target = waist + config_.carry_above_waist * up;
      break;
  }
  ++step_;

  ToolIkStep step;
  step.damping = config_.damping;
  step.point_offset = centre - tool.translation();
  step.position_error = target - centre;
  const double max_step = phase_ == Phase::kUnder ? config_.max_step_under : config_.max_step;
  if (step.position_error.norm() > max_step) {
    step.position_error *= max_step / step.position_error.norm();
  }
  // The scoop (tool x) points away from the base with its open side (tool y) up.
  Eigen::Matrix3d wanted;
  wanted.col(0) = outward;
  wanted.col(1) = up;
  wanted.col(2) = outward.cross(up);
  const Eigen::AngleAxisd turn(wanted * tool.linear().transpose());
  step.rotation_error = std::min(turn.angle(), config_.max_turn) * turn.axis();
  step.free_axis = up;
  RobotGains reaching = assets_->config.gains;
  reaching.action_multiplier *= config_.motor_response;
  return tool_ik_action(rig, jacobian, step, reaching);
}

}  // namespace assistive_sim
