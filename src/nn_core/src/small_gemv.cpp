#include "small_gemv.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace nn_core::detail {

#if defined(__AVX512F__)
namespace {

/// y[o] = b[o] + dot(W row o, x) for one input row.
void gemv_row(const float* x, const float* w, const float* b, float* y, int64_t out, int64_t in) {
  const int64_t full = in & ~int64_t{15};
  const __mmask16 tail = static_cast<__mmask16>((1u << (in - full)) - 1u);
  int64_t o = 0;
  for (; o + 4 <= out; o += 4) {
    const float* w0 = w + o * in;
    const float* w1 = w0 + in;
    const float* w2 = w1 + in;
    const float* w3 = w2 + in;
    __m512 a0 = _mm512_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
    for (int64_t i = 0; i < full; i += 16) {
      const __m512 xv = _mm512_loadu_ps(x + i);
      a0 = _mm512_fmadd_ps(_mm512_loadu_ps(w0 + i), xv, a0);
      a1 = _mm512_fmadd_ps(_mm512_loadu_ps(w1 + i), xv, a1);
      a2 = _mm512_fmadd_ps(_mm512_loadu_ps(w2 + i), xv, a2);
      a3 = _mm512_fmadd_ps(_mm512_loadu_ps(w3 + i), xv, a3);
    }
    if (tail != 0) {
      const __m512 xv = _mm512_maskz_loadu_ps(tail, x + full);
      a0 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(tail, w0 + full), xv, a0);
      a1 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(tail, w1 + full), xv, a1);
      a2 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(tail, w2 + full), xv, a2);
      a3 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(tail, w3 + full), xv, a3);
    }
    y[o] = _mm512_reduce_add_ps(a0) + (b ? b[o] : 0.0f);
    y[o + 1] = _mm512_reduce_add_ps(a1) + (b ? b[o + 1] : 0.0f);
    y[o + 2] = _mm512_reduce_add_ps(a2) + (b ? b[o + 2] : 0.0f);
    y[o + 3] = _mm512_reduce_add_ps(a3) + (b ? b[o + 3] : 0.0f);
  }
  for (; o < out; ++o) {
    const float* w0 = w + o * in;
    __m512 a0 = _mm512_setzero_ps();
    for (int64_t i = 0; i < full; i += 16) {
      a0 = _mm512_fmadd_ps(_mm512_loadu_ps(w0 + i), _mm512_loadu_ps(x + i), a0);
    }
    if (tail != 0) {
      a0 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(tail, w0 + full),
                           _mm512_maskz_loadu_ps(tail, x + full), a0);
    }
    y[o] = _mm512_reduce_add_ps(a0) + (b ? b[o] : 0.0f);
  }
}

}  // namespace

bool small_linear(const float* x, const float* w, const float* b, float* y, int64_t rows,
                  int64_t out, int64_t in) {
  if (rows > kSmallLinearMaxRows) return false;
  for (int64_t r = 0; r < rows; ++r) gemv_row(x + r * in, w, b, y + r * out, out, in);
  return true;
}
#else
bool small_linear(const float*, const float*, const float*, float*, int64_t, int64_t, int64_t) {
  return false;
}
#endif

}  // namespace nn_core::detail
