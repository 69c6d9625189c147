#pragma once
// Matrix products on Eigen's GEMM: matmul, batched matmul and the fused linear layer op.

#include "nn_core/tensor.hpp"

namespace nn_core {

/// (m, k) x (k, n); (..., m, k) x (k, n) as one GEMM; or (b.., m, k) x (b.., k, n) with equal
/// leading dimensions as a batch of GEMMs. Other shapes throw std::invalid_argument.
Tensor matmul(const Tensor& a, const Tensor& b);

/// x (..., in) times weight (out, in) transposed, plus bias (out) if defined: torch's F.linear.
Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias = Tensor());

}  // namespace nn_core
