#include "assistive_sim/tool_ik_step.hpp"

#include <Eigen/Cholesky>

namespace assistive_sim {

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
  const Eigen::Matrix<double, 6, 6> jjt =
      j * j.transpose() + step.damping * step.damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 7, 1> dq = j.transpose() * jjt.ldlt().solve(error);
  const double per_step = gains.action_multiplier * gains.frame_skip;
  return (dq / per_step).cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace assistive_sim
