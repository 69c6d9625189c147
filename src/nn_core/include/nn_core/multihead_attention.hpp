#pragma once
// Multi-head attention (torch::nn::MultiheadAttention with batch_first=True).

#include "nn_core/linear.hpp"
#include "nn_core/module.hpp"

namespace nn_core {

class MultiheadAttention : public Module {
 public:
  /// Parameters as torch names and initialises them: in_proj_weight (3E, E) xavier-uniform,
  /// in_proj_bias (3E) zeros, out_proj (Linear E -> E) with a zero bias. `dropout` acts on the
  /// attention weights in training mode, with masks from a generator seeded by `dropout_seed`
  /// (extra_state() entry "dropout_generator").
  /// Throws std::invalid_argument unless num_heads divides embed_dim.
  MultiheadAttention(int64_t embed_dim, int64_t num_heads, Generator& generator,
                     float dropout = 0.0f, uint64_t dropout_seed = 0);

  /// query (B, T, E), key and value (B, S, E); attn_mask undefined or (T, S) with nonzero =
  /// masked. Returns (B, T, E). When query, key and value are the same tensor the three
  /// projections run as one product (self-attention).
  Tensor forward(const Tensor& query, const Tensor& key, const Tensor& value,
                 const Tensor& attn_mask = Tensor());

  int64_t embed_dim() const { return embed_dim_; }
  int64_t num_heads() const { return num_heads_; }

  Tensor in_proj_weight;
  Tensor in_proj_bias;
  std::shared_ptr<Linear> out_proj;

 private:
  int64_t embed_dim_;
  int64_t num_heads_;
  float dropout_;
  Generator dropout_generator_;
};

}  // namespace nn_core
