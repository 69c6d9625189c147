#include "jaco_model/manipulability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "jaco_model/jacobian.hpp"

namespace jaco_model {

double joint_limit_weight(double q, double lower, double upper) {
  const double half_range = (upper - lower) / 2.0;
  if (!(half_range > 0.0)) return 0.001;
  // Assistive Gym robot.py: 1 - 0.5^((r - |r - q + l|) / (0.05 r) + 1), floored at 0.001.
  const double margin = half_range - std::abs(half_range - q + lower);
  return std::max(0.001, 1.0 - std::pow(0.5, margin / (0.05 * half_range) + 1.0));
}

Eigen::VectorXd joint_limit_weights(const Model& model, const Eigen::VectorXd& q) {
  model.check_configuration(q, "joint_limit_weights: q");
  Eigen::VectorXd weights(model.nq);
  for (int i = 0; i < model.nq; ++i)
    weights[i] = joint_limit_weight(q[i], model.lower_limits[i], model.upper_limits[i]);
  return weights;
}

double weighted_isotropy(const Matrix6Xd& jacobian, const Eigen::VectorXd& weights) {
  if (jacobian.cols() != weights.size())
    throw std::invalid_argument("weighted_isotropy: expected one weight per Jacobian column (" +
                                std::to_string(jacobian.cols()) + "), got " +
                                std::to_string(weights.size()));
  const Eigen::Matrix<double, 6, 6> product =
      (jacobian * weights.asDiagonal()).lazyProduct(jacobian.transpose());
  const double trace = product.trace();
  if (!(trace > 0.0)) return 0.0;
  const double determinant = std::max(0.0, product.determinant());
  return std::pow(determinant, 1.0 / 6.0) / (trace / 6.0);
}

double manipulability(const Model& model, Data& data, const Eigen::VectorXd& q, int frame) {
  // Columns of joints that do not move the frame are zero and drop out of J W J^T.
  const Matrix6Xd& jacobian = frame_jacobian(model, data, q, frame);
  return weighted_isotropy(jacobian, joint_limit_weights(model, q));
}

}  // namespace jaco_model
