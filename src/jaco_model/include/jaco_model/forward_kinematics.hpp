#pragma once
// Forward kinematics: the pose of every link and frame for a configuration.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "jaco_model/data.hpp"
#include "jaco_model/model.hpp"

namespace jaco_model {

/// Writes data.link_poses, data.frame_poses and data.q for `q` (nq, rad) and returns
/// data.link_poses. Poses are in the root link frame. Throws std::invalid_argument on a q of the
/// wrong size or with a non-finite entry.
const std::vector<Eigen::Isometry3d>& forward_kinematics(const Model& model, Data& data,
                                                         const Eigen::VectorXd& q);

/// The pose of `frame` from the last forward_kinematics. Throws std::logic_error if
/// forward_kinematics has not run on `data`, std::invalid_argument on a bad frame id.
const Eigen::Isometry3d& frame_pose(const Model& model, const Data& data, int frame);

}  // namespace jaco_model
