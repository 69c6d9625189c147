#pragma once
// Pre-norm transformer decoder layer and stack (torch::nn::TransformerDecoderLayer with
// norm_first=True, batch_first=True, activation="gelu"), as Diffusion Policy's transformer uses.

#include <memory>
#include <vector>

#include "nn_core/dropout.hpp"
#include "nn_core/layer_norm.hpp"
#include "nn_core/linear.hpp"
#include "nn_core/multihead_attention.hpp"

namespace nn_core {

struct TransformerDecoderLayerOptions {
  int64_t d_model = 0;
  int64_t nhead = 1;
  int64_t dim_feedforward = 0;  // 0 means 4 * d_model (Diffusion Policy)
  float dropout = 0.1f;         // torch default
  uint64_t dropout_seed = 0;    // seeds this layer's dropout generators
};

/// x = x + SA(norm1(x), tgt_mask); x = x + CA(norm2(x), memory, memory_mask);
/// x = x + linear2(dropout(gelu(linear1(norm3(x))))), each branch followed by dropout.
/// Parameter names match torch: self_attn.*, multihead_attn.*, linear1.*, linear2.*, norm1..3.*.
class TransformerDecoderLayer : public Module {
 public:
  TransformerDecoderLayer(const TransformerDecoderLayerOptions& options, Generator& generator);
  /// tgt (B, T, E), memory (B, S, E); masks undefined or (T, T) and (T, S), nonzero = masked.
  Tensor forward(const Tensor& tgt, const Tensor& memory, const Tensor& tgt_mask = Tensor(),
                 const Tensor& memory_mask = Tensor());

  std::shared_ptr<MultiheadAttention> self_attn;
  std::shared_ptr<MultiheadAttention> multihead_attn;
  std::shared_ptr<Linear> linear1;
  std::shared_ptr<Linear> linear2;
  std::shared_ptr<LayerNorm> norm1, norm2, norm3;
  std::shared_ptr<Dropout> dropout, dropout1, dropout2, dropout3;
};

/// `num_layers` layers registered as "layers.0", "layers.1", ... (torch::nn::TransformerDecoder
/// without a final norm). Layer i's dropout seed is options.dropout_seed + 16 * i.
class TransformerDecoder : public Module {
 public:
  TransformerDecoder(const TransformerDecoderLayerOptions& options, int64_t num_layers,
                     Generator& generator);
  Tensor forward(const Tensor& tgt, const Tensor& memory, const Tensor& tgt_mask = Tensor(),
                 const Tensor& memory_mask = Tensor());

  std::vector<std::shared_ptr<TransformerDecoderLayer>> layers;
};

/// The (T, T) causal mask: 1 above the diagonal (position t may not see s > t).
Tensor causal_mask(int64_t size);

}  // namespace nn_core
