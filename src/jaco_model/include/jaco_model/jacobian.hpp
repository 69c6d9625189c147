#pragma once
// Geometric Jacobians of frames.

#include <Eigen/Core>

#include "jaco_model/data.hpp"
#include "jaco_model/model.hpp"

namespace jaco_model {

/// Runs forward_kinematics(q) and writes data.jacobian, the (6, nq) geometric Jacobian of the
/// origin of `frame`: rows 0-2 its linear velocity, rows 3-5 its angular velocity, both in root
/// frame axes (Pinocchio's LOCAL_WORLD_ALIGNED). Columns of joints that do not move the frame are
/// zero. Returns data.jacobian. Throws std::invalid_argument on a bad q or frame id.
const Matrix6Xd& frame_jacobian(const Model& model, Data& data, const Eigen::VectorXd& q,
                                int frame);

}  // namespace jaco_model
