#include "assistive_sim/scripted_feeding_controller.hpp"

#include <jaco_model/jacobian.hpp>
#include <stdexcept>

#include "assistive_sim/props.hpp"

namespace assistive_sim {

ScriptedFeedingController::ScriptedFeedingController(std::shared_ptr<const FeedingAssets> assets,
                                                     const ScriptedFeedingConfig& config)
    : assets_(std::move(assets)),
      config_(config),
      data_(assets_->robot.kinematics),
      arm_q_index_(assets_->robot.arm_kinematics_index) {
  const RobotRig& rig = assets_->robot;
  q_ = Eigen::VectorXd::Zero(rig.kinematics.nq);
  for (int k = 0; k < rig.kinematics.nq; ++k) {
    for (int finger : rig.finger_joints) {
      if (finger == rig.kinematics_to_robot_joint[k]) q_[k] = rig.finger_opening;
    }
  }
}

void ScriptedFeedingController::reset() {
  approached_ = false;
  has_reference_ = false;
}

Eigen::VectorXd ScriptedFeedingController::act(const Eigen::VectorXd& observation) {
  if (observation.size() != 25) {
    throw std::invalid_argument(
        "ScriptedFeedingController: observation: wrong size: expected 25, got " +
        std::to_string(observation.size()));
  }
  for (int a = 0; a < 7; ++a) q_[arm_q_index_[a]] = observation[10 + a];
  const RobotRig& rig = assets_->robot;
  const jaco_model::Matrix6Xd& jacobian =
      jaco_model::frame_jacobian(rig.kinematics, data_, q_, rig.tool_frame);
  const Eigen::Isometry3d& spoon = data_.frame_poses[rig.tool_frame];
  if (!has_reference_) {
    reference_orientation_ = spoon.linear();
    has_reference_ = true;
  }
  const Eigen::Vector3d mouth = observation.segment<3>(0) - observation.segment<3>(7);
  const Eigen::Quaterniond head(observation[23], observation[20], observation[21], observation[22]);
  const Eigen::Vector3d face_normal = head * Eigen::Vector3d(0, -1, 0);
  const Eigen::Vector3d food_offset =
      spoon.linear() * (props::spoon_bowl_frame() * Eigen::Vector3d(0, 0, config_.food_height));
  const Eigen::Vector3d food = spoon.translation() + food_offset;

  const Eigen::Vector3d approach = mouth + config_.approach_distance * face_normal;
  if (!approached_ && (food - approach).norm() < config_.switch_distance) approached_ = true;
  const Eigen::Vector3d waypoint =
      approached_ ? Eigen::Vector3d(mouth - config_.insertion * face_normal) : approach;
  Eigen::Vector3d position_error = waypoint - food;
  if (position_error.norm() > config_.max_step) {
    position_error *= config_.max_step / position_error.norm();
  }
  const Eigen::AngleAxisd rotation_error(reference_orientation_ * spoon.linear().transpose());
  Eigen::Matrix<double, 6, 1> error;
  error << position_error, rotation_error.angle() * rotation_error.axis();

  // Jacobian of the food point (not the spoon frame origin), arm columns only.
  Eigen::Matrix<double, 6, 7> j;
  for (int a = 0; a < 7; ++a) {
    const auto column = jacobian.col(arm_q_index_[a]);
    j.block<3, 1>(0, a) = column.head<3>() + column.tail<3>().cross(food_offset);
    j.block<3, 1>(3, a) = column.tail<3>();
  }
  const Eigen::Matrix<double, 6, 6> jjt =
      j * j.transpose() +
      config_.damping * config_.damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 7, 1> dq = j.transpose() * jjt.ldlt().solve(error);
  const double per_step =
      assets_->config.gains.action_multiplier * assets_->config.gains.frame_skip;
  return (dq / per_step).cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace assistive_sim
