#pragma once
// Proves the package's third-party dependencies are found and linked (replaced as the package
// grows).
namespace nn_core {
/// Multiplies a 2x3 by a 3x2 matrix with Eigen and returns the trace of the product.
float eigen_matmul_trace_check();
}  // namespace nn_core
