#pragma once
// An AVX-512 GEMM for the shapes of a training step (hundreds to thousands of rows, 7 to 1024
// columns) and of a transposed inference product (7 to 1024 rows, 5 to 63 columns): C += A B with
// A read through strides (so A may be a transpose without a copy) and B row-major. Eigen's GEMM
// repacks both operands on every call and reaches about half of what this register-blocked
// kernel does on them (see the package README).

#include <cstdint>

namespace nn_core::detail {

/// C (m x n, row stride ldc) += A (m x k) * B (k x n), where A(r, p) = a[r * a_row + p * a_col]
/// and B(p, j) = b[p * ldb + j]. Returns false (doing nothing) when the build lacks AVX-512.
bool panel_gemm(int64_t m, int64_t n, int64_t k, const float* a, int64_t a_row, int64_t a_col,
                const float* b, int64_t ldb, float* c, int64_t ldc);

/// Whether panel_gemm runs (the build has AVX-512).
bool panel_gemm_available();

}  // namespace nn_core::detail
