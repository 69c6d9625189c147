#include "panel_gemm.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <algorithm>

namespace nn_core::detail {

#if defined(__AVX512F__)
namespace {

constexpr int64_t kCols = 32;        // columns of C per block: two AVX-512 vectors
constexpr int64_t kWideRows = 8;     // rows per micro-kernel call with two vectors of columns
constexpr int64_t kNarrowRows = 16;  // rows per call with one (a last block of <= 16 columns)
constexpr int64_t kDepth = 256;      // k per pass, so a B panel (kDepth x kCols) stays in L1

/// C[0..R) x [0..16 V) += A panel x B panel over `depth`, with V = 1 or 2 AVX-512 vectors of
/// columns; masks select the valid columns. Two vectors take up to 8 rows and one vector up to
/// 16 (16 accumulators either way). The accumulators are named registers (GCC keeps arrays of
/// them on the stack as well, storing them on every iteration).
template <int R, int V>
void micro_kernel(int64_t depth, const float* a, int64_t a_row, int64_t a_col, const float* b,
                  int64_t ldb, float* c, int64_t ldc, __mmask16 m0, __mmask16 m1) {
  static_assert((V == 2 && R >= 1 && R <= 8) || (V == 1 && R >= 1 && R <= 16),
                "micro_kernel: 1 to 8 rows of two vectors or 1 to 16 rows of one");
#define NN_CORE_ROWS(X) \
  X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11) X(12) X(13) X(14) X(15)
#define NN_CORE_LOAD(i)                                               \
  __m512 c0_##i = _mm512_setzero_ps(), c1_##i = _mm512_setzero_ps();  \
  if (i < R) {                                                        \
    c0_##i = _mm512_maskz_loadu_ps(m0, c + i * ldc);                  \
    if (V == 2) c1_##i = _mm512_maskz_loadu_ps(m1, c + i * ldc + 16); \
  }
  NN_CORE_ROWS(NN_CORE_LOAD)
  for (int64_t p = 0; p < depth; ++p) {
    const __m512 b0 = _mm512_maskz_loadu_ps(m0, b + p * ldb);
    const __m512 b1 = V == 2 ? _mm512_maskz_loadu_ps(m1, b + p * ldb + 16) : b0;
    const float* ap = a + p * a_col;
#define NN_CORE_FMA(i)                                    \
  if (i < R) {                                            \
    const __m512 av = _mm512_set1_ps(ap[i * a_row]);      \
    c0_##i = _mm512_fmadd_ps(av, b0, c0_##i);             \
    if (V == 2) c1_##i = _mm512_fmadd_ps(av, b1, c1_##i); \
  }
    NN_CORE_ROWS(NN_CORE_FMA)
  }
#define NN_CORE_STORE(i)                                             \
  if (i < R) {                                                       \
    _mm512_mask_storeu_ps(c + i * ldc, m0, c0_##i);                  \
    if (V == 2) _mm512_mask_storeu_ps(c + i * ldc + 16, m1, c1_##i); \
  }
  NN_CORE_ROWS(NN_CORE_STORE)
#undef NN_CORE_STORE
#undef NN_CORE_FMA
#undef NN_CORE_LOAD
#undef NN_CORE_ROWS
}

using Kernel = void (*)(int64_t, const float*, int64_t, int64_t, const float*, int64_t, float*,
                        int64_t, __mmask16, __mmask16);

/// One kernel per row count: two vectors of columns (8 rows at most)...
constexpr Kernel kWideKernels[kWideRows + 1] = {nullptr,
                                                micro_kernel<1, 2>,
                                                micro_kernel<2, 2>,
                                                micro_kernel<3, 2>,
                                                micro_kernel<4, 2>,
                                                micro_kernel<5, 2>,
                                                micro_kernel<6, 2>,
                                                micro_kernel<7, 2>,
                                                micro_kernel<8, 2>};
/// ... or one (16 rows at most), for a last block of at most 16 columns.
constexpr Kernel kNarrowKernels[kNarrowRows + 1] = {nullptr,
                                                    micro_kernel<1, 1>,
                                                    micro_kernel<2, 1>,
                                                    micro_kernel<3, 1>,
                                                    micro_kernel<4, 1>,
                                                    micro_kernel<5, 1>,
                                                    micro_kernel<6, 1>,
                                                    micro_kernel<7, 1>,
                                                    micro_kernel<8, 1>,
                                                    micro_kernel<9, 1>,
                                                    micro_kernel<10, 1>,
                                                    micro_kernel<11, 1>,
                                                    micro_kernel<12, 1>,
                                                    micro_kernel<13, 1>,
                                                    micro_kernel<14, 1>,
                                                    micro_kernel<15, 1>,
                                                    micro_kernel<16, 1>};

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
      const bool narrow = cols <= 16;
      const int64_t block_rows = narrow ? kNarrowRows : kWideRows;
      const Kernel* kernels = narrow ? kNarrowKernels : kWideKernels;
      const __mmask16 m0 = lanes(cols);
      const __mmask16 m1 = lanes(cols - 16);
      const float* bp = b + p0 * ldb + j0;
      for (int64_t i0 = 0; i0 < m; i0 += block_rows) {
        const int64_t rows = std::min(block_rows, m - i0);
        kernels[rows](depth, a + i0 * a_row + p0 * a_col, a_row, a_col, bp, ldb, c + i0 * ldc + j0,
                      ldc, m0, m1);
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
