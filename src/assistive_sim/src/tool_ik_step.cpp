#include "assistive_sim/tool_ik_step.hpp"

#include <Eigen/Cholesky>
#include <jaco_model/jacobian.hpp>
#include <stdexcept>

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
  const Eigen::Matrix<double, 6, 6> jjt =
      j * j.transpose() + step.damping * step.damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 7, 1> dq = j.transpose() * jjt.ldlt().solve(error);
  const double per_step = gains.action_multiplier * gains.frame_skip;
  return (dq / per_step).cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace assistive_sim
