#include "nn_core/attention.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "gemm_config.hpp"
#include "op_support.hpp"
#include "softmax_rows.hpp"

namespace nn_core {

namespace {

using StridedMap = Eigen::Map<detail::RowMatrix, 0, Eigen::OuterStride<>>;
using ConstStridedMap = Eigen::Map<const detail::RowMatrix, 0, Eigen::OuterStride<>>;

/// Head h of a token-major (B, L, E) tensor for batch b: an (L, D) view with row stride E.
StridedMap head(float* p, int64_t b, int64_t h, int64_t len, int64_t d, int64_t e) {
  return StridedMap(p + b * len * e + h * d, len, d, Eigen::OuterStride<>(e));
}
ConstStridedMap head(const float* p, int64_t b, int64_t h, int64_t len, int64_t d, int64_t e) {
  return ConstStridedMap(p + b * len * e + h * d, len, d, Eigen::OuterStride<>(e));
}

struct Dims {
  int64_t batch, t, s, e, heads, d;
};

}  // namespace

Tensor scaled_dot_product_attention(const Tensor& q, const Tensor& k, const Tensor& v,
                                    const AttentionOptions& options) {
  const char* name = "scaled_dot_product_attention";
  detail::require_defined(name, q);
  detail::require_defined(name, k);
  detail::require_defined(name, v);
  if (q.dim() != 3 || k.dim() != 3 || k.shape() != v.shape() || q.size(0) != k.size(0) ||
      q.size(2) != k.size(2)) {
    throw std::invalid_argument(std::string(name) +
                                ": needs q (B, T, E), k and v (B, S, E); got q " + q.shape().str() +
                                ", k " + k.shape().str() + ", v " + v.shape().str());
  }
  const Dims dims{q.size(0),         q.size(1),
                  k.size(1),         q.size(2),
                  options.num_heads, options.num_heads > 0 ? q.size(2) / options.num_heads : 0};
  if (options.num_heads <= 0 || dims.heads * dims.d != dims.e) {
    throw std::invalid_argument(std::string(name) + ": num_heads " +
                                std::to_string(options.num_heads) +
                                " must divide E = " + std::to_string(dims.e));
  }
  if (options.mask.defined() && options.mask.shape() != Shape{dims.t, dims.s}) {
    throw std::invalid_argument(std::string(name) + ": mask must be [" + std::to_string(dims.t) +
                                ", " + std::to_string(dims.s) + "], got " +
                                options.mask.shape().str());
  }
  const bool use_dropout = options.dropout > 0.0f;
  if (use_dropout && (options.dropout >= 1.0f || options.generator == nullptr)) {
    throw std::invalid_argument(std::string(name) +
                                ": dropout must be < 1 and comes with a generator");
  }
  detail::configure_gemm();
  const float scale = 1.0f / std::sqrt(static_cast<float>(dims.d));
  const int64_t block = dims.t * dims.s;
  // weights: softmax probabilities (B, H, T, S); dropped: the same after dropout (if any).
  auto weights =
      std::make_shared<FloatBuffer>(static_cast<size_t>(dims.batch * dims.heads * block));
  std::shared_ptr<FloatBuffer> dropped;
  if (use_dropout) dropped = std::make_shared<FloatBuffer>(weights->size());
  Tensor out = detail::empty_like_shape(q.shape());
  const float* mask = options.mask.defined() ? options.mask.data() : nullptr;
  const float keep_scale = use_dropout ? 1.0f / (1.0f - options.dropout) : 1.0f;
  for (int64_t b = 0; b < dims.batch; ++b) {
    for (int64_t h = 0; h < dims.heads; ++h) {
      float* p = weights->data() + (b * dims.heads + h) * block;
      auto scores = detail::matrix(p, dims.t, dims.s);
      scores.noalias() = scale * (head(q.data(), b, h, dims.t, dims.d, dims.e) *
                                  head(k.data(), b, h, dims.s, dims.d, dims.e).transpose());
      for (int64_t r = 0; r < dims.t; ++r) {
        detail::softmax_row(p + r * dims.s, dims.s, mask ? mask + r * dims.s : nullptr);
      }
      const float* used = p;
      if (use_dropout) {
        float* pd = dropped->data() + (b * dims.heads + h) * block;
        for (int64_t i = 0; i < block; ++i) {
          pd[i] = options.generator->uniform() < options.dropout ? 0.0f : p[i] * keep_scale;
        }
        used = pd;
      }
      head(out.data(), b, h, dims.t, dims.d, dims.e).noalias() =
          detail::matrix(used, dims.t, dims.s) * head(v.data(), b, h, dims.s, dims.d, dims.e);
    }
  }
  detail::record(
      out,
      [dims, scale, block, weights, dropped, keep_scale](TensorImpl& output, const auto& inputs) {
        const float* qd = inputs[0]->data.data();
        const float* kd = inputs[1]->data.data();
        const float* vd = inputs[2]->data.data();
        float* gq = detail::grad_target(*inputs[0]);
        float* gk = detail::grad_target(*inputs[1]);
        float* gv = detail::grad_target(*inputs[2]);
        const float* go = output.grad.data();
        detail::RowMatrix grad_weights(dims.t, dims.s);
        detail::RowMatrix grad_scores(dims.t, dims.s);
        for (int64_t b = 0; b < dims.batch; ++b) {
          for (int64_t h = 0; h < dims.heads; ++h) {
            const float* p = weights->data() + (b * dims.heads + h) * block;
            const float* used = dropped ? dropped->data() + (b * dims.heads + h) * block : p;
            const auto g_out = head(go, b, h, dims.t, dims.d, dims.e);
            if (gv != nullptr) {
              head(gv, b, h, dims.s, dims.d, dims.e).noalias() +=
                  detail::matrix(used, dims.t, dims.s).transpose() * g_out;
            }
            if (gq == nullptr && gk == nullptr) continue;
            grad_weights.noalias() = g_out * head(vd, b, h, dims.s, dims.d, dims.e).transpose();
            if (dropped) {
              // d(used)/d(p) is keep_scale where kept, 0 where dropped.
              for (int64_t i = 0; i < block; ++i) {
                grad_weights.data()[i] *= used[i] != 0.0f ? keep_scale : 0.0f;
              }
            }
            grad_scores.setZero();
            for (int64_t r = 0; r < dims.t; ++r) {
              detail::softmax_row_backward(p + r * dims.s, grad_weights.data() + r * dims.s,
                                           grad_scores.data() + r * dims.s, dims.s);
            }
            if (gq != nullptr) {
              head(gq, b, h, dims.t, dims.d, dims.e).noalias() +=
                  scale * (grad_scores * head(kd, b, h, dims.s, dims.d, dims.e));
            }
            if (gk != nullptr) {
              head(gk, b, h, dims.s, dims.d, dims.e).noalias() +=
                  scale * (grad_scores.transpose() * head(qd, b, h, dims.t, dims.d, dims.e));
            }
          }
        }
      },
      q, k, v);
  return out;
}

}  // namespace nn_core
