#include "human_model/joint_limits.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "human_model/kinematics.hpp"

namespace human_model {

JointLimits nominal_limits(const Body& body) {
  JointLimits limits{Eigen::VectorXd::Zero(kNumJoints), Eigen::VectorXd::Zero(kNumJoints)};
  for (int i = 0; i < kNumJoints; ++i) {
    limits.lower[i] = body.joints[i].lower;
    limits.upper[i] = body.joints[i].upper;
  }
  return limits;
}

JointLimits scaled_limits(const Body& body, double limit_scale) {
  if (!(std::isfinite(limit_scale) && limit_scale > 0.0 && limit_scale <= 1.0)) {
    std::ostringstream message;
    message << "scaled_limits: limit_scale must be in (0, 1] (got " << limit_scale << ")";
    throw std::invalid_argument(message.str());
  }
  JointLimits limits = nominal_limits(body);
  limits.lower.head(kNumScalableJoints) *= limit_scale;
  limits.upper.head(kNumScalableJoints) *= limit_scale;
  return limits;
}

Eigen::VectorXd clamp_to_limits(const JointLimits& limits, const Eigen::VectorXd& q) {
  check_joint_vector(q, "clamp_to_limits: q");
  return q.cwiseMax(limits.lower).cwiseMin(limits.upper);
}

}  // namespace human_model
