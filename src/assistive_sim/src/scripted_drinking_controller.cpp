#include "assistive_sim/scripted_drinking_controller.hpp"

#include <algorithm>
#include <cmath>

#include "assistive_sim/cup.hpp"
#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {

namespace {

/// The rim point the water leaves from: the lowest one, or while the cup is nearly upright (no
/// lowest point yet) the one leaning toward `toward`. Vectors in one frame; `axis` unit.
Eigen::Vector3d pouring_lip(const Eigen::Vector3d& rim, const Eigen::Vector3d& axis,
                            const Eigen::Vector3d& up, const Eigen::Vector3d& toward,
                            double radius) {
  auto in_rim_plane = [&axis](const Eigen::Vector3d& v) { return v - v.dot(axis) * axis; };
  constexpr double kMinLean = 0.3;  // sine of the tilt below which the face direction blends in
  Eigen::Vector3d down = in_rim_plane(-up);
  if (down.norm() < kMinLean) down += (kMinLean - down.norm()) * in_rim_plane(toward).normalized();
  return rim + radius * down.normalized();
}

}  // namespace

ScriptedDrinkingController::ScriptedDrinkingController(std::shared_ptr<const DrinkingAssets> assets,
                                                       const ScriptedDrinkingConfig& config)
    : assets_(std::move(assets)),
      config_(config),
      data_(assets_->robot.kinematics),
      q_(assets_->robot.nominal_kinematics_q()) {}

void ScriptedDrinkingController::reset() {
  pouring_ = false;
  tilt_ = 0.0;
  has_reference_ = false;
}

Eigen::VectorXd ScriptedDrinkingController::act(const Eigen::VectorXd& observation) {
  const RobotRig& rig = assets_->robot;
  const jaco_model::Matrix6Xd& jacobian = tool_jacobian_at_observation(
      rig, observation, JointsInObservation{}, "ScriptedDrinkingController", q_, data_);
  const Eigen::Isometry3d& cup = data_.frame_poses[rig.tool_frame];
  const Eigen::Vector3d top = cup * cup::top_centre_in_tool();
  const Eigen::Vector3d axis = (top - cup * cup::bottom_centre_in_tool()).normalized();
  if (!has_reference_) {
    reference_axis_ = axis;
    has_reference_ = true;
  }
  // Everything in the robot base frame.
  const Eigen::Vector3d up = rig.base.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d mouth = observation.segment<3>(0) - observation.segment<3>(7);
  const Eigen::Quaterniond head(observation[23], observation[20], observation[21], observation[22]);
  Eigen::Vector3d face = head * Eigen::Vector3d(0, -1, 0);
  face = (face - face.dot(up) * up).normalized();              // horizontal, out of the face
  const Eigen::Vector3d across = face.cross(up).normalized();  // tilting about it tips toward -face

  const Eigen::Vector3d approach =
      mouth + config_.approach_distance * face - config_.approach_below * up;
  if (!pouring_ && (top - approach).norm() < config_.switch_distance) pouring_ = true;
  const Eigen::Vector3d wanted_axis = Eigen::AngleAxisd(tilt_, across) * reference_axis_;
  const double axis_error = std::acos(std::clamp(axis.dot(wanted_axis), -1.0, 1.0));
  // The wanted tilt advances only while the cup keeps up with it, so the arm is never asked for
  // a rotation it cannot follow (which pulled the lip away from the mouth).
  if (pouring_ && axis_error < config_.max_tilt_lead) {
    tilt_ = std::min(config_.max_tilt, tilt_ + config_.tilt_rate);
  }

  ToolIkStep step;
  step.damping = config_.damping;
  if (pouring_) {
    const Eigen::Vector3d lip =
        pouring_lip(cup * cup::rim_centre_in_tool(), axis, up, -face, cup::lip_radius());
    step.point_offset = lip - cup.translation();
    step.position_error = mouth + config_.lip_offset * face - lip;
  } else {
    step.point_offset = top - cup.translation();
    step.position_error = approach - top;
  }
  if (step.position_error.norm() > config_.max_step) {
    step.position_error *= config_.max_step / step.position_error.norm();
  }
  const Eigen::Vector3d turn = axis.cross(wanted_axis);
  if (turn.norm() > 1e-12) step.rotation_error = axis_error * turn.normalized();
  step.free_axis = axis;
  // The slow motors reach only motor_response of a target delta per step: ask for that much more.
  RobotGains reaching = assets_->config.gains;
  reaching.action_multiplier *= config_.motor_response;
  return tool_ik_action(rig, jacobian, step, reaching);
}

}  // namespace assistive_sim
