#include "assistive_sim/scripted_feeding_controller.hpp"

#include "assistive_sim/props.hpp"
#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {

ScriptedFeedingController::ScriptedFeedingController(std::shared_ptr<const FeedingAssets> assets,
                                                     const ScriptedFeedingConfig& config)
    : assets_(std::move(assets)),
      config_(config),
      data_(assets_->robot.kinematics),
      q_(assets_->robot.nominal_kinematics_q()) {}

void ScriptedFeedingController::reset() {
  approached_ = false;
  has_reference_ = false;
}

Eigen::VectorXd ScriptedFeedingController::act(const Eigen::VectorXd& observation) {
  const RobotRig& rig = assets_->robot;
  const jaco_model::Matrix6Xd& jacobian = tool_jacobian_at_observation(
      rig, observation, JointsInObservation{}, "ScriptedFeedingController", q_, data_);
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
  ToolIkStep step;
  step.point_offset = food_offset;  // the food, not the spoon frame origin
  step.position_error = waypoint - food;
  if (step.position_error.norm() > config_.max_step) {
    step.position_error *= config_.max_step / step.position_error.norm();
  }
  // Once at the mouth the spoon tips about the horizontal across the face (config_.tip).
  const Eigen::Vector3d up = rig.base.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = face_normal.cross(up).normalized();
  const Eigen::Matrix3d wanted_orientation =
      approached_ ? Eigen::Matrix3d(Eigen::AngleAxisd(config_.tip, across) * reference_orientation_)
                  : reference_orientation_;
  const Eigen::AngleAxisd rotation_error(wanted_orientation * spoon.linear().transpose());
  step.rotation_error = rotation_error.angle() * rotation_error.axis();
  step.damping = config_.damping;
  return tool_ik_action(rig, jacobian, step, assets_->config.gains);
}

}  // namespace assistive_sim
