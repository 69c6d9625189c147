#pragma once
// One damped least-squares step of the arm toward a Cartesian correction of a point on the tool,
// turned into an action (delta joint targets per env.py take_step). The scripted controllers of
// Feeding and Drinking are sequences of such steps.
#include <jaco_model/data.hpp>

#include "assistive_sim/robot_rig.hpp"

namespace assistive_sim {

struct ToolIkStep {
  /// From the tool frame origin to the controlled point, robot base axes (m).
  Eigen::Vector3d point_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // wanted motion of the point, m
  Eigen::Vector3d rotation_error = Eigen::Vector3d::Zero();  // wanted rotation (axis * angle)
  double damping = 0.05;                                     // DLS lambda
};

/// `jacobian` is jaco_model's frame Jacobian of rig.tool_frame (robot base axes). Returns the
/// 7-d action, clipped to [-1, 1], whose joint deltas (action x multiplier x frame_skip) are
/// J^T (J J^T + lambda^2 I)^-1 [position_error; rotation_error] with J the point's arm
/// Jacobian.
Eigen::VectorXd tool_ik_action(const RobotRig& rig, const jaco_model::Matrix6Xd& jacobian,
                               const ToolIkStep& step, const RobotGains& gains);

}  // namespace assistive_sim
