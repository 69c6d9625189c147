#include "panel_gemm.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <algorithm>

namespace nn_core::detail {

#if defined(__AVX512F__)
namespace {

constexpr int64_t kRows = 8;      // rows of C per micro-kernel call: 16 accumulators with kCols
constexpr int64_t kCols = 32;     // two AVX-512 vectors
constexpr int64_t kDepth = 256;   // k per pass, so a B panel (kDepth x kCols) stays in L1

/// C[0..R) x [0..32) += A panel x B panel over `depth`; masks select the valid columns. The
/// accumulators are named registers (GCC keeps arrays of them on the stack as well, storing them
/// on every iteration).
template <int R>
void micro_kernel(int64_t depth, const float* a, int64_t a_row, int64_t a_col, const float* b,
                  int64_t ldb, float* c, int64_t ldc, __mmask16 m0, __mmask16 m1) {
  static_assert(R >= 1 && R <= 8, "micro_kernel: 1 to 8 rows");
#define NN_CORE_ROWS(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7)
#define NN_CORE_LOAD(i)                                           \
  __m512 c0_##i = _mm512_setzero_ps(), c1_##i = _mm512_setzero_ps(); \
  if (i < R) {                                                    \
    c0_##i = _mm512_maskz_loadu_ps(m0, c + i * ldc);              \
    c1_##i = _mm512_maskz_loadu_ps(m1, c + i * ldc + 16);         \
  }
  NN_CORE_ROWS(NN_CORE_LOAD)
  for (int64_t p = 0; p < depth; ++p) {
    const __m512 b0 = _mm512_maskz_loadu_ps(m0, b + p * ldb);
    const __m512 b1 = _mm512_maskz_loadu_ps(m1, b + p * ldb + 16);
    const float* ap = a + p * a_col;
#define NN_CORE_FMA(i)                                 \
  if (i < R) {                                         \
    const __m512 av = _mm512_set1_ps(ap[i * a_row]);   \
    c0_##i = _mm512_fmadd_ps(av, b0, c0_##i);          \
    c1_##i = _mm512_fmadd_ps(av, b1, c1_##i);          \
  }
    NN_CORE_ROWS(NN_CORE_FMA)
  }
#define NN_CORE_STORE(i)                                \
  if (i < R) {                                          \
    _mm512_mask_storeu_ps(c + i * ldc, m0, c0_##i);      \
    _mm512_mask_storeu_ps(c + i * ldc + 16, m1, c1_##i); \
  }
  NN_CORE_ROWS(NN_CORE_STORE)
#undef NN_CORE_STORE
#undef NN_CORE_FMA
#undef NN_CORE_LOAD
#undef NN_CORE_ROWS
}

using Kernel = void (*)(int64_t, const float*, int64_t, int64_t, const float*, int64_t, float*,
                        int64_t, __mmask16, __mmask16);
constexpr Kernel kKernels[kRows + 1] = {nullptr,         micro_kernel<1>, micro_kernel<2>,
                                        micro_kernel<3>, micro_kernel<4>, micro_kernel<5>,
                                        micro_kernel<6>, micro_kernel<7>, micro_kernel<8>};

__mmask16 lanes(int64_t count) {
  if (count <= 0) return 0;
  if (count >= 16) return static_cast<__mmask16>(0xFFFF);
  return static_cast<__mmask16>((1u << count) - 1u);
}

}  // namespace

bool panel_gemm(int64_t m, int64_t n, int64_t k, const float* a, int64_t a_row, int64_t a_col,
                const float* b, int64_t ldb, float* c, int64_t ldc) {
  for (int64_t p0 = 0; p0 < k; p0 += kDepth) {
    const int64_t depth = std::min(kDepth, k - p0);
    for (int64_t j0 = 0; j0 < n; j0 += kCols) {
      const int64_t cols = std::min(kCols, n - j0);
      const __mmask16 m0 = lanes(cols);
      const __mmask16 m1 = lanes(cols - 16);
      const float* bp = b + p0 * ldb + j0;
      for (int64_t i0 = 0; i0 < m; i0 += kRows) {
        const int64_t rows = std::min(kRows, m - i0);
        kKernels[rows](depth, a + i0 * a_row + p0 * a_col, a_row, a_col, bp, ldb,
                       c + i0 * ldc + j0, ldc, m0, m1);
      }
    }
  }
  return true;
}

bool panel_gemm_available() {
  return true;
}
#else
bool panel_gemm(int64_t, int64_t, int64_t, const float*, int64_t, int64_t, const float*, int64_t,
                float*, int64_t) {
  return false;
}

bool panel_gemm_available() {
  return false;
}
#endif

}  // namespace nn_core::detail
