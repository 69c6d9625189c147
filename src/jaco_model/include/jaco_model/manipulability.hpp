#pragma once
// The joint-limit-weighted kinematic index (JLWKI) that Assistive Gym uses to rank base poses.

#include <Eigen/Core>

#include "jaco_model/data.hpp"
#include "jaco_model/model.hpp"

namespace jaco_model {

/// JLWKI of `frame` at q: with J the (6, n) Jacobian over the n joints that move the frame and
/// W = diag(w_i), w_i = max(0.001, 1 - 0.5^((r - |r - q_i + l|) / (0.05 r) + 1)), r = (u - l) / 2,
/// returns det(J W J^T)^(1/6) / (tr(J W J^T) / 6): 1 for an isotropic arm far from its limits,
/// towards 0 near singularities and limits. Writes data.jacobian. Throws std::invalid_argument on
/// a bad q or frame id.
double manipulability(const Model& model, Data& data, const Eigen::VectorXd& q, int frame);

/// The weights w_i above for every q entry (nq).
Eigen::VectorXd joint_limit_weights(const Model& model, const Eigen::VectorXd& q);

/// One weight w(q) of a joint with limits [lower, upper] (0.001 when upper <= lower).
double joint_limit_weight(double q, double lower, double upper);

/// The index above for a given (6, n) Jacobian and n weights: det(J W J^T)^(1/6) /
/// (tr(J W J^T) / 6), 0 when the trace is 0. Throws std::invalid_argument on a size mismatch.
double weighted_isotropy(const Matrix6Xd& jacobian, const Eigen::VectorXd& weights);

}  // namespace jaco_model
