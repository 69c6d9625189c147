#pragma once
// Fused multi-head scaled dot-product attention on token-major tensors.

#include "nn_core/generator.hpp"
#include "nn_core/tensor.hpp"

namespace nn_core {

struct AttentionOptions {
  int64_t num_heads = 1;
  /// Optional (T, S) mask, nonzero = query t may not attend to key s (torch's boolean attn_mask).
  Tensor mask;
  /// Dropout on the attention weights (training only); needs `generator` when > 0.
  float dropout = 0.0f;
  Generator* generator = nullptr;
};

/// softmax(Q K^T / sqrt(D) masked) V per head, with q (B, T, E), k and v (B, S, E), E = H * D and
/// head h taking features [h D, (h + 1) D). Returns (B, T, E). One op: heads are never split into
/// separate tensors, and backward reuses the saved attention weights.
Tensor scaled_dot_product_attention(const Tensor& q, const Tensor& k, const Tensor& v,
                                    const AttentionOptions& options);

}  // namespace nn_core
