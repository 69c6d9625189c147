#pragma once
// Joint limits as vectors over all joints, nominal or scaled by the `limits` impairment.
#include <Eigen/Core>

#include "human_model/body.hpp"

namespace human_model {

struct JointLimits {
  Eigen::VectorXd lower;  // (kNumJoints) rad; 0 for the fixed joint 24
  Eigen::VectorXd upper;  // (kNumJoints) rad; 0 for the fixed joint 24
};

/// Limits of reference section 3.2 (limit_scale 1).
JointLimits nominal_limits(const Body& body);

/// Lower and upper limits of joints 0-23 multiplied by `limit_scale`, as human_creation.py does;
/// waist and legs keep theirs. Throws std::invalid_argument unless 0 < limit_scale <= 1.
JointLimits scaled_limits(const Body& body, double limit_scale);

/// `q` with every entry clamped into [lower, upper]; checks the size.
Eigen::VectorXd clamp_to_limits(const JointLimits& limits, const Eigen::VectorXd& q);

}  // namespace human_model
