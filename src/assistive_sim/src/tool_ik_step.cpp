#include "assistive_sim/tool_ik_step.hpp"

#include <Eigen/Cholesky>
#include <jaco_model/jacobian.hpp>
#include <stdexcept>
#include <string>

namespace assistive_sim {

const jaco_model::Matrix6Xd& tool_jacobian_at_observation(
    const RobotRig& rig, const Eigen::VectorXd& observation, const JointsInObservation& layout,
    const std::string& controller, Eigen::VectorXd& q, jaco_model::Data& data) {
  if (observation.size() != layout.observation_size) {
    throw std::invalid_argument(controller + ": observation: wrong size: expected " +
                                std::to_string(layout.observation_size) + ", got " +
                                std::to_string(observation.size()));
  }
  for (int a = 0; a < 7; ++a) {
    q[rig.arm_kinematics_index[a]] = observation[layout.first_joint + a];
  }
  return jaco_model::frame_jacobian(rig.kinematics, data, q, rig.tool_frame);
}

Eigen::VectorXd tool_ik_action(const RobotRig& rig, const jaco_model::Matrix6Xd& jacobian,
                               const ToolIkStep& step, const RobotGains& gains) {
  Eigen::Matrix<double, 6, 1> error;
  error << step.position_error, step.rotation_error;
  // Jacobian of the point (not the tool frame origin), arm columns only.
  Eigen::Matrix<double, 6, 7> j;
  for (int a = 0; a < 7; ++a) {
    const auto column = jacobian.col(rig.arm_kinematics_index[a]);
    j.block<3, 1>(0, a) = column.head<3>() + column.tail<3>().cross(step.point_offset);
    j.block<3, 1>(3, a) = column.tail<3>();
  }
  if (!step.free_axis.isZero()) {
    const Eigen::Matrix3d projection =
        Eigen::Matrix3d::Identity() - step.free_axis * step.free_axis.transpose();
    j.bottomRows<3>() = projection * j.bottomRows<3>();
    error.tail<3>() = projection * error.tail<3>();
  }
  if (step.rotation_weight != 1.0) {
    j.bottomRows<3>() *= step.rotation_weight;
    error.tail<3>() *= step.rotation_weight;
  }
  const Eigen::Matrix<double, 6, 6> damping =
      step.damping * step.damping * Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 7, 1> dq;
  if (step.joint_weights.size() == 0) {
    dq = j.transpose() * (j * j.transpose() + damping).ldlt().solve(error);
  } else if (step.joint_weights.size() == 7) {
    const Eigen::Matrix<double, 7, 6> wjt = step.joint_weights.asDiagonal() * j.transpose();
    dq = wjt * (j * wjt + damping).ldlt().solve(error);
  } else {
    throw std::invalid_argument(
        "tool_ik_action: joint_weights must be empty or have 7 entries (got " +
        std::to_string(step.joint_weights.size()) + ")");
  }
  const double per_step = gains.action_multiplier * gains.frame_skip;
  return (dq / per_step).cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace assistive_sim
