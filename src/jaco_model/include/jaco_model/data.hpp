#pragma once
// The mutable buffers the kinematics algorithms write, one per thread or environment.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "jaco_model/model.hpp"

namespace jaco_model {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Data {
  explicit Data(const Model& model);

  std::vector<Eigen::Isometry3d> link_poses;   // (links) in the root frame; by forward_kinematics
  std::vector<Eigen::Isometry3d> frame_poses;  // (frames) in the root frame; by forward_kinematics
  Eigen::VectorXd q;                           // (nq) configuration of the last forward_kinematics
  bool kinematics_valid = false;               // true once forward_kinematics has run
  Matrix6Xd jacobian;                          // (6, nq) by frame_jacobian / manipulability

  /// True if the buffer sizes match `model` (the model this Data was made for).
  bool fits(const Model& model) const;
};

}  // namespace jaco_model
