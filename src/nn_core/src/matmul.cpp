#include "nn_core/matmul.hpp"

#include <string>

#include "gemm_config.hpp"
#include "op_support.hpp"
#include "small_gemv.hpp"

namespace nn_core {

namespace {

using detail::matrix;

std::string shapes_of(const Tensor& a, const Tensor& b) {
  return a.shape().str() + " and " + b.shape().str();
}

/// One GEMM when b is 2-D (a's leading dimensions fold into rows), a batch otherwise.
struct MatmulPlan {
  int64_t batch;  // number of independent products (1 when b is 2-D)
  int64_t m, k, n;
  Shape out_shape;
};

MatmulPlan plan_matmul(const Tensor& a, const Tensor& b) {
  const Shape& sa = a.shape();
  const Shape& sb = b.shape();
  if (sa.rank() < 2 || sb.rank() < 2) {
    throw std::invalid_argument("matmul: both operands need rank >= 2, got " + shapes_of(a, b));
  }
  const int64_t k = sa[sa.rank() - 1];
  if (sb[sb.rank() - 2] != k) {
    throw std::invalid_argument("matmul: inner dimensions differ: " + shapes_of(a, b));
  }
  const int64_t n = sb[sb.rank() - 1];
  std::vector<int64_t> out = sa.to_vector();
  out.back() = n;
  if (sb.rank() == 2) return {1, sa.numel() / k, k, n, Shape(out)};
  if (sa.rank() != sb.rank()) {
    throw std::invalid_argument("matmul: batched operands need equal rank, got " + shapes_of(a, b));
  }
  for (int i = 0; i + 2 < sa.rank(); ++i) {
    if (sa[i] != sb[i]) {
      throw std::invalid_argument("matmul: batch dimensions differ: " + shapes_of(a, b));
    }
  }
  const int64_t m = sa[sa.rank() - 2];
  return {sa.numel() / (m * k), m, k, n, Shape(out)};
}

}  // namespace

Tensor matmul(const Tensor& a, const Tensor& b) {
  detail::require_defined("matmul", a);
  detail::require_defined("matmul", b);
  detail::configure_gemm();
  const MatmulPlan p = plan_matmul(a, b);
  Tensor out = detail::empty_like_shape(p.out_shape);
  for (int64_t i = 0; i < p.batch; ++i) {
    matrix(out.data() + i * p.m * p.n, p.m, p.n).noalias() =
        matrix(a.data() + i * p.m * p.k, p.m, p.k) * matrix(b.data() + i * p.k * p.n, p.k, p.n);
  }
  detail::record(
      out,
      [p](TensorImpl& output, const auto& inputs) {
        const float* pa = inputs[0]->data.data();
        const float* pb = inputs[1]->data.data();
        const float* g = output.grad.data();
        float* ga = detail::grad_target(*inputs[0]);
        float* gb = detail::grad_target(*inputs[1]);
        for (int64_t i = 0; i < p.batch; ++i) {
          const auto gi = matrix(g + i * p.m * p.n, p.m, p.n);
          if (ga != nullptr) {
            matrix(ga + i * p.m * p.k, p.m, p.k).noalias() +=
                gi * matrix(pb + i * p.k * p.n, p.k, p.n).transpose();
          }
          if (gb != nullptr) {
            matrix(gb + i * p.k * p.n, p.k, p.n).noalias() +=
                matrix(pa + i * p.m * p.k, p.m, p.k).transpose() * gi;
          }
        }
      },
      a, b);
  return out;
}

Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  detail::require_defined("linear", x);
  detail::require_defined("linear", weight);
  if (weight.dim() != 2 || x.dim() < 1 || x.shape().back() != weight.size(1)) {
    throw std::invalid_argument("linear: input (..., in) and weight (out, in) disagree: input " +
                                x.shape().str() + ", weight " + weight.shape().str());
  }
  const int64_t in = weight.size(1);
  const int64_t out_features = weight.size(0);
  if (bias.defined() && (bias.dim() != 1 || bias.size(0) != out_features)) {
    throw std::invalid_argument("linear: bias must have shape [" + std::to_string(out_features) +
                                "], got " + bias.shape().str());
  }
  detail::configure_gemm();
  const int64_t rows = x.numel() / in;
  Tensor out = detail::empty_like_shape(x.shape().with(-1, out_features));
  const float* bias_data = bias.defined() ? bias.data() : nullptr;
  if (!detail::small_linear(x.data(), weight.data(), bias_data, out.data(), rows, out_features,
                            in)) {
    auto y = matrix(out.data(), rows, out_features);
    const auto product =
        matrix(x.data(), rows, in) * matrix(weight.data(), out_features, in).transpose();
    if (bias_data != nullptr) {
      y.rowwise() = detail::row_vector(bias_data, out_features);
      y.noalias() += product;
    } else {
      y.noalias() = product;
    }
  }
  auto backward = [rows, in, out_features](TensorImpl& output, const auto& inputs) {
    const auto g = matrix(static_cast<const float*>(output.grad.data()), rows, out_features);
    if (float* gx = detail::grad_target(*inputs[0])) {
      matrix(gx, rows, in).noalias() += g * matrix(inputs[1]->data.data(), out_features, in);
    }
    if (float* gw = detail::grad_target(*inputs[1])) {
      matrix(gw, out_features, in).noalias() +=
          g.transpose() * matrix(inputs[0]->data.data(), rows, in);
    }
    if (inputs.size() > 2) {
      if (float* gb = detail::grad_target(*inputs[2])) {
        matrix(gb, 1, out_features) += g.colwise().sum();
      }
    }
  };
  if (bias.defined()) {
    detail::record(out, backward, x, weight, bias);
  } else {
    detail::record(out, backward, x, weight);
  }
  return out;
}

}  // namespace nn_core
