#include "nn_core/dependency_check.hpp"

#include <Eigen/Dense>

namespace nn_core {
float eigen_matmul_trace_check() {
  Eigen::Matrix<float, 2, 3> a;
  a << 1, 2, 3, 4, 5, 6;
  const Eigen::Matrix<float, 3, 2> b = a.transpose();
  return (a * b).trace();
}
}  // namespace nn_core
