#include "jaco_model/manipulability.hpp"

#include <algorithm>
#include <cmath>

#include "jaco_model/jacobian.hpp"

namespace jaco_model {

Eigen::VectorXd joint_limit_weights(const Model& model, const Eigen::VectorXd& q) {
  model.check_configuration(q, "joint_limit_weights: q");
  Eigen::VectorXd weights(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    const double lower = model.lower_limits[i];
    const double half_range = (model.upper_limits[i] - lower) / 2.0;
    if (!(half_range > 0.0)) {
      weights[i] = 0.001;
      continue;
    }
    // Assistive Gym robot.py: 1 - 0.5^((r - |r - q + l|) / (0.05 r) + 1), floored at 0.001.
    const double margin = half_range - std::abs(half_range - q[i] + lower);
    weights[i] = std::max(0.001, 1.0 - std::pow(0.5, margin / (0.05 * half_range) + 1.0));
  }
  return weights;
}

double manipulability(const Model& model, Data& data, const Eigen::VectorXd& q, int frame) {
  const Matrix6Xd& jacobian = frame_jacobian(model, data, q, frame);
  const Eigen::VectorXd weights = joint_limit_weights(model, q);
  // Columns of joints that do not move the frame are zero and drop out of J W J^T.
  const Eigen::Matrix<double, 6, 6> product =
      (jacobian * weights.asDiagonal()).lazyProduct(jacobian.transpose());
  const double trace = product.trace();
  if (!(trace > 0.0)) return 0.0;
  const double determinant = std::max(0.0, product.determinant());
  return std::pow(determinant, 1.0 / 6.0) / (trace / 6.0);
}

}  // namespace jaco_model
