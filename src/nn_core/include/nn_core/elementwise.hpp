#pragma once
// Unary element-wise math and activation functions, each differentiable.

#include "nn_core/tensor.hpp"

namespace nn_core {

Tensor exp(const Tensor& x);
Tensor log(const Tensor& x);
Tensor sqrt(const Tensor& x);
Tensor abs(const Tensor& x);
/// x raised to a constant exponent.
Tensor pow(const Tensor& x, float exponent);
Tensor square(const Tensor& x);
/// Limits to [low, high]; the gradient passes where low <= x <= high (as torch.clamp).
Tensor clamp(const Tensor& x, float low, float high);

Tensor relu(const Tensor& x);
Tensor tanh(const Tensor& x);
Tensor sigmoid(const Tensor& x);
/// x * sigmoid(x).
Tensor silu(const Tensor& x);
/// The exact (erf) GELU, torch's default.
Tensor gelu(const Tensor& x);
/// log(1 + exp(x)), computed stably (equal to x in float32 above x = 17, as torch's threshold
/// of 20 gives).
Tensor softplus(const Tensor& x);
/// x * tanh(softplus(x)).
Tensor mish(const Tensor& x);

}  // namespace nn_core
