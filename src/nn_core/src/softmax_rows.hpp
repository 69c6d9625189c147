#pragma once
// Row kernels shared by softmax, masked_softmax and attention.

#include <cmath>
#include <cstdint>
#include <limits>

namespace nn_core::detail {

/// In place: row = softmax(row), entries with mask[i] != 0 (mask may be null) set to 0.
/// A fully masked row becomes all zeros.
inline void softmax_row(float* row, int64_t n, const float* mask) {
  float max = -std::numeric_limits<float>::infinity();
  for (int64_t i = 0; i < n; ++i) {
    if (mask == nullptr || mask[i] == 0.0f) max = row[i] > max ? row[i] : max;
  }
  if (max == -std::numeric_limits<float>::infinity()) {
    for (int64_t i = 0; i < n; ++i) row[i] = 0.0f;
    return;
  }
  float total = 0.0f;
  for (int64_t i = 0; i < n; ++i) {
    const bool masked = mask != nullptr && mask[i] != 0.0f;
    row[i] = masked ? 0.0f : std::exp(row[i] - max);
    total += row[i];
  }
  const float inv = 1.0f / total;
  for (int64_t i = 0; i < n; ++i) row[i] *= inv;
}

/// grad_x += y * (grad_y - dot(grad_y, y)) for one softmax row.
inline void softmax_row_backward(const float* y, const float* grad_y, float* grad_x, int64_t n) {
  float dot = 0.0f;
  for (int64_t i = 0; i < n; ++i) dot += grad_y[i] * y[i];
  for (int64_t i = 0; i < n; ++i) grad_x[i] += y[i] * (grad_y[i] - dot);
}

}  // namespace nn_core::detail
