#pragma once
// One damped least-squares step of the arm toward a Cartesian correction of a point on the tool,
// turned into an action (delta joint targets per env.py take_step). The scripted controllers of
// Feeding and Drinking are sequences of such steps.
#include <jaco_model/data.hpp>
#include <string>

#include "assistive_sim/robot_rig.hpp"

namespace assistive_sim {

struct ToolIkStep {
  /// From the tool frame origin to the controlled point, robot base axes (m).
  Eigen::Vector3d point_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // wanted motion of the point, m
  Eigen::Vector3d rotation_error = Eigen::Vector3d::Zero();  // wanted rotation (axis * angle)
  /// Unit axis (robot base) about which the tool's rotation is left free, e.g. a cup's symmetry
  /// axis; zero: the whole orientation is controlled.
  Eigen::Vector3d free_axis = Eigen::Vector3d::Zero();
  double damping = 0.05;  // DLS lambda
  /// Weight of the rotation rows against the position rows (< 1: the position comes first).
  double rotation_weight = 1.0;
  /// (7) weight of each arm joint in the step, e.g. jaco_model's joint-limit weights so that a
  /// joint near its limit moves less; empty: every joint 1.
  Eigen::VectorXd joint_weights;
};

/// Where a task's observation holds the Jaco's seven joint angles.
struct JointsInObservation {
  int observation_size = 25;  // Feeding and Drinking (Arm Manipulation: 31)
  int first_joint = 10;       // index of joint 1 (Arm Manipulation: 7)
};

/// Reads the arm joint angles of a Jaco task observation into `q` (jaco_model order; the other
/// entries are kept) and returns the Jacobian of rig.tool_frame; `data` then holds the frame
/// poses. Throws std::invalid_argument naming `controller` on a wrong size.
const jaco_model::Matrix6Xd& tool_jacobian_at_observation(
    const RobotRig& rig, const Eigen::VectorXd& observation, const JointsInObservation& layout,
    const std::string& controller, Eigen::VectorXd& q, jaco_model::Data& data);

/// `jacobian` is jaco_model's frame Jacobian of rig.tool_frame (robot base axes). Returns the
/// 7-d action, clipped to [-1, 1], whose joint deltas (action x multiplier x frame_skip) are
/// W J^T (J W J^T + lambda^2 I)^-1 [position_error; rotation_error] with J the point's arm
/// Jacobian, its rotation rows and error scaled by rotation_weight, and W the diagonal of
/// joint_weights (I when empty); with a free axis a, the rotation rows and error are projected by
/// I - a a^T. Throws std::invalid_argument when joint_weights is neither empty nor 7 long.
Eigen::VectorXd tool_ik_action(const RobotRig& rig, const jaco_model::Matrix6Xd& jacobian,
                               const ToolIkStep& step, const RobotGains& gains);

}  // namespace assistive_sim
