#pragma once
// Binary element-wise ops with NumPy broadcasting (bias-like operands, scalars, (..., 1) columns).

#include "nn_core/tensor.hpp"

namespace nn_core {

// Shapes broadcast as in NumPy/PyTorch: aligned from the last dimension, a dimension of 1 (or a
// missing one) stretches. Incompatible shapes throw std::invalid_argument printing both shapes.
Tensor add(const Tensor& a, const Tensor& b);
Tensor sub(const Tensor& a, const Tensor& b);
Tensor mul(const Tensor& a, const Tensor& b);
Tensor div(const Tensor& a, const Tensor& b);
/// Element-wise minimum; on ties each input receives half the gradient (as torch.minimum).
Tensor minimum(const Tensor& a, const Tensor& b);
/// Element-wise maximum; on ties each input receives half the gradient (as torch.maximum).
Tensor maximum(const Tensor& a, const Tensor& b);

/// scale * x + shift in one op (the scalar forms of the operators below use it).
Tensor affine(const Tensor& x, float scale, float shift);
/// numerator / x.
Tensor scalar_div(float numerator, const Tensor& x);

inline Tensor operator+(const Tensor& a, const Tensor& b) {
  return add(a, b);
}
inline Tensor operator-(const Tensor& a, const Tensor& b) {
  return sub(a, b);
}
inline Tensor operator*(const Tensor& a, const Tensor& b) {
  return mul(a, b);
}
inline Tensor operator/(const Tensor& a, const Tensor& b) {
  return div(a, b);
}
inline Tensor operator-(const Tensor& x) {
  return affine(x, -1.0f, 0.0f);
}
inline Tensor operator+(const Tensor& x, float s) {
  return affine(x, 1.0f, s);
}
inline Tensor operator+(float s, const Tensor& x) {
  return affine(x, 1.0f, s);
}
inline Tensor operator-(const Tensor& x, float s) {
  return affine(x, 1.0f, -s);
}
inline Tensor operator-(float s, const Tensor& x) {
  return affine(x, -1.0f, s);
}
inline Tensor operator*(const Tensor& x, float s) {
  return affine(x, s, 0.0f);
}
inline Tensor operator*(float s, const Tensor& x) {
  return affine(x, s, 0.0f);
}
inline Tensor operator/(const Tensor& x, float s) {
  return affine(x, 1.0f / s, 0.0f);
}
inline Tensor operator/(float s, const Tensor& x) {
  return scalar_div(s, x);
}

/// The broadcast result shape of a and b; throws std::invalid_argument naming `op` if they clash.
Shape broadcast_shape(const Shape& a, const Shape& b, const char* op);

}  // namespace nn_core
