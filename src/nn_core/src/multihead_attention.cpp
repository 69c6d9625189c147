#include "nn_core/multihead_attention.hpp"

#include <stdexcept>
#include <string>

#include "nn_core/attention.hpp"
#include "nn_core/init.hpp"
#include "nn_core/matmul.hpp"
#include "nn_core/shape_ops.hpp"

namespace nn_core {

MultiheadAttention::MultiheadAttention(int64_t embed_dim, int64_t num_heads, Generator& generator,
                                       float dropout, uint64_t dropout_seed)
    : embed_dim_(embed_dim),
      num_heads_(num_heads),
      dropout_(dropout),
      dropout_generator_(dropout_seed) {
  if (embed_dim <= 0 || num_heads <= 0 || embed_dim % num_heads != 0) {
    throw std::invalid_argument("MultiheadAttention: num_heads (" + std::to_string(num_heads) +
                                ") must be > 0 and divide embed_dim (" + std::to_string(embed_dim) +
                                ")");
  }
  if (!(dropout >= 0.0f && dropout < 1.0f)) {
    throw std::invalid_argument("MultiheadAttention: dropout must be in [0, 1), got " +
                                std::to_string(dropout));
  }
  in_proj_weight =
      register_parameter("in_proj_weight", Tensor::empty(Shape{3 * embed_dim, embed_dim}));
  init::xavier_uniform_(in_proj_weight, 1.0f, generator);
  in_proj_bias = register_parameter("in_proj_bias", Tensor::zeros(Shape{3 * embed_dim}));
  out_proj = register_module("out_proj", std::make_shared<Linear>(embed_dim, embed_dim, generator));
  init::zeros_(out_proj->bias);
  register_generator("dropout_generator", &dropout_generator_);
}

Tensor MultiheadAttention::forward(const Tensor& query, const Tensor& key, const Tensor& value,
                                   const Tensor& attn_mask) {
  const int64_t e = embed_dim_;
  for (const Tensor* t : {&query, &key, &value}) {
    if (!t->defined() || t->dim() != 3 || t->size(2) != e) {
      throw std::invalid_argument("MultiheadAttention: inputs must be (B, L, " + std::to_string(e) +
                                  "), got " +
                                  (t->defined() ? t->shape().str() : std::string("none")));
    }
  }
  Tensor q, k, v;
  if (query.impl() == key.impl() && key.impl() == value.impl()) {
    const Tensor qkv = linear(query, in_proj_weight, in_proj_bias);
    q = slice(qkv, -1, 0, e);
    k = slice(qkv, -1, e, 2 * e);
    v = slice(qkv, -1, 2 * e, 3 * e);
  } else {
    q = linear(query, slice(in_proj_weight, 0, 0, e), slice(in_proj_bias, 0, 0, e));
    if (key.impl() == value.impl()) {
      const Tensor kv =
          linear(key, slice(in_proj_weight, 0, e, 3 * e), slice(in_proj_bias, 0, e, 3 * e));
      k = slice(kv, -1, 0, e);
      v = slice(kv, -1, e, 2 * e);
    } else {
      k = linear(key, slice(in_proj_weight, 0, e, 2 * e), slice(in_proj_bias, 0, e, 2 * e));
      v = linear(value, slice(in_proj_weight, 0, 2 * e, 3 * e),
                 slice(in_proj_bias, 0, 2 * e, 3 * e));
    }
  }
  AttentionOptions options;
  options.num_heads = num_heads_;
  options.mask = attn_mask;
  if (is_training() && dropout_ > 0.0f) {
    options.dropout = dropout_;
    options.generator = &dropout_generator_;
  }
  return out_proj->forward(scaled_dot_product_attention(q, k, v, options));
}

}  // namespace nn_core
