#include "jaco_model/random_configuration.hpp"

#include <algorithm>
#include <cmath>

namespace jaco_model {

Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    const bool continuous = model.joints[model.q_joints[i]].type == JointType::kContinuous;
    const double lower =
        continuous ? std::max(model.lower_limits[i], -M_PI) : model.lower_limits[i];
    const double upper = continuous ? std::min(model.upper_limits[i], M_PI) : model.upper_limits[i];
    const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    q[i] = lower + (upper - lower) * unit;
  }
  return q;
}

}  // namespace jaco_model
