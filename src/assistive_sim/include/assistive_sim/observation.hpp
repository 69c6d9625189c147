#pragma once
// Observation helpers shared by every task (assistive_gym.md §1.5): joint angles wrapped to
// [-pi, pi) and poses written as position plus quaternion (x, y, z, w).
#include <Eigen/Geometry>
#include <cmath>

namespace assistive_sim {

/// (q + pi) mod 2 pi - pi: the angle in [-pi, pi) (env.py's wrap of the joint angles).
inline double wrap_angle(double q) {
  return q - 2 * M_PI * std::floor((q + M_PI) / (2 * M_PI));
}

/// Writes `pose` into out[at, at + 7): position, then the quaternion x, y, z, w with w >= 0 (one
/// sign per rotation; PyBullet returns either). `out` must have room.
inline void write_pose(const Eigen::Isometry3d& pose, Eigen::VectorXd& out, Eigen::Index at) {
  out.segment<3>(at) = pose.translation();
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  out.segment<4>(at + 3) = q.coeffs();  // Eigen stores x, y, z, w
}

}  // namespace assistive_sim
