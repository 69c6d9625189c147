#include "nn_core/transformer.hpp"

#include <stdexcept>
#include <string>

#include "nn_core/arithmetic.hpp"
#include "nn_core/elementwise.hpp"

namespace nn_core {

TransformerDecoderLayer::TransformerDecoderLayer(const TransformerDecoderLayerOptions& options,
                                                 Generator& generator) {
  const int64_t e = options.d_model;
  const int64_t ff = options.dim_feedforward > 0 ? options.dim_feedforward : 4 * e;
  if (e <= 0) {
    throw std::invalid_argument("TransformerDecoderLayer: d_model must be > 0, got " +
                                std::to_string(e));
  }
  const uint64_t seed = options.dropout_seed;
  self_attn = register_module("self_attn", std::make_shared<MultiheadAttention>(
                                               e, options.nhead, generator, options.dropout, seed));
  multihead_attn = register_module(
      "multihead_attn",
      std::make_shared<MultiheadAttention>(e, options.nhead, generator, options.dropout, seed + 1));
  linear1 = register_module("linear1", std::make_shared<Linear>(e, ff, generator));
  dropout = register_module("dropout", std::make_shared<Dropout>(options.dropout, seed + 2));
  linear2 = register_module("linear2", std::make_shared<Linear>(ff, e, generator));
  norm1 = register_module("norm1", std::make_shared<LayerNorm>(e));
  norm2 = register_module("norm2", std::make_shared<LayerNorm>(e));
  norm3 = register_module("norm3", std::make_shared<LayerNorm>(e));
  dropout1 = register_module("dropout1", std::make_shared<Dropout>(options.dropout, seed + 3));
  dropout2 = register_module("dropout2", std::make_shared<Dropout>(options.dropout, seed + 4));
  dropout3 = register_module("dropout3", std::make_shared<Dropout>(options.dropout, seed + 5));
}

Tensor TransformerDecoderLayer::forward(const Tensor& tgt, const Tensor& memory,
                                        const Tensor& tgt_mask, const Tensor& memory_mask) {
  Tensor x = tgt;
  const Tensor h1 = norm1->forward(x);
  x = x + dropout1->forward(self_attn->forward(h1, h1, h1, tgt_mask));
  const Tensor h2 = norm2->forward(x);
  x = x + dropout2->forward(multihead_attn->forward(h2, memory, memory, memory_mask));
  const Tensor h3 = norm3->forward(x);
  x = x + dropout3->forward(linear2->forward(dropout->forward(gelu(linear1->forward(h3)))));
  return x;
}

TransformerDecoder::TransformerDecoder(const TransformerDecoderLayerOptions& options,
                                       int64_t num_layers, Generator& generator) {
  if (num_layers <= 0) {
    throw std::invalid_argument("TransformerDecoder: num_layers must be > 0, got " +
                                std::to_string(num_layers));
  }
  for (int64_t i = 0; i < num_layers; ++i) {
    TransformerDecoderLayerOptions layer_options = options;
    layer_options.dropout_seed = options.dropout_seed + 16 * static_cast<uint64_t>(i);
    layers.push_back(
        register_module("layers." + std::to_string(i),
                        std::make_shared<TransformerDecoderLayer>(layer_options, generator)));
  }
}

Tensor TransformerDecoder::forward(const Tensor& tgt, const Tensor& memory, const Tensor& tgt_mask,
                                   const Tensor& memory_mask) {
  Tensor x = tgt;
  for (const auto& layer : layers) x = layer->forward(x, memory, tgt_mask, memory_mask);
  return x;
}

Tensor causal_mask(int64_t size) {
  if (size <= 0)
    throw std::invalid_argument("causal_mask: size must be > 0, got " + std::to_string(size));
  Tensor mask = Tensor::zeros(Shape{size, size});
  for (int64_t t = 0; t < size; ++t) {
    for (int64_t s = t + 1; s < size; ++s) mask.data()[t * size + s] = 1.0f;
  }
  return mask;
}

}  // namespace nn_core
