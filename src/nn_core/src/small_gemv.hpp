#pragma once
// Matrix-vector kernel for linear layers applied to one or a few rows (acting in an environment):
// Eigen's row-major GEMV reaches about a quarter of what four interleaved AVX-512 dot products do
// at these sizes (measured 0.33 vs 0.09 us for 64x64).

#include <cstdint>

namespace nn_core::detail {

/// Largest number of input rows small_linear handles.
constexpr int64_t kSmallLinearMaxRows = 4;

/// y (rows, out) = x (rows, in) W^T + b, W (out, in) row-major, b may be null. Returns false
/// (doing nothing) when the CPU build lacks AVX-512 or rows > kSmallLinearMaxRows.
bool small_linear(const float* x, const float* w, const float* b, float* y, int64_t rows,
                  int64_t out, int64_t in);

}  // namespace nn_core::detail
