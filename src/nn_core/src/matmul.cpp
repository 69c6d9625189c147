#include "nn_core/matmul.hpp"

#include <string>

#include "gemm_config.hpp"
#include "op_support.hpp"
#include "panel_gemm.hpp"
#include "parallel.hpp"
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

/// Linear layers with at least this many input rows (a training batch of tokens) run on
/// panel_gemm as x W^T with W transposed once; fewer rows (an inference chunk) run it as W x^T,
/// transposing only the rows, and keep Eigen for their backward pass.
constexpr int64_t kPanelGemmMinRows = 64;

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
  const int64_t macs = rows * in * out_features;
  const bool panel = rows >= kPanelGemmMinRows && detail::panel_gemm_available();
  const bool few_rows =
      !panel && rows > detail::kSmallLinearMaxRows && detail::panel_gemm_available();
  if (panel) {
    // y = bias + x W^T, with W^T (in, out) packed once so panel_gemm reads rows of it.
    FloatBuffer weight_t(static_cast<size_t>(in * out_features));
    matrix(weight_t.data(), in, out_features) = matrix(weight.data(), out_features, in).transpose();
    detail::parallel_rows(rows, macs, [&](int64_t r0, int64_t r1) {
      auto y = matrix(out.data() + r0 * out_features, r1 - r0, out_features);
      if (bias_data != nullptr) {
        y.rowwise() = detail::row_vector(bias_data, out_features);
      } else {
        y.setZero();
      }
      detail::panel_gemm(r1 - r0, out_features, in, x.data() + r0 * in, in, 1, weight_t.data(),
                         out_features, y.data(), out_features);
    });
  } else if (few_rows) {
    // y^T = W x^T (+ bias per row of y^T): only these few rows of x and y are transposed, and
    // W is read as it is, where the training-batch path's W^T would cost as much as the product.
    detail::parallel_rows(rows, macs, [&](int64_t r0, int64_t r1) {
      const int64_t n = r1 - r0;
      FloatBuffer x_t(static_cast<size_t>(in * n));
      FloatBuffer y_t(static_cast<size_t>(out_features * n));
      matrix(x_t.data(), in, n) = matrix(x.data() + r0 * in, n, in).transpose();
      auto yt = matrix(y_t.data(), out_features, n);
      if (bias_data != nullptr) {
        yt.colwise() = Eigen::Map<const Eigen::VectorXf>(bias_data, out_features);
      } else {
        yt.setZero();
      }
      detail::panel_gemm(out_features, n, in, weight.data(), in, 1, x_t.data(), n, y_t.data(), n);
      matrix(out.data() + r0 * out_features, n, out_features) = yt.transpose();
    });
  } else if (!detail::small_linear(x.data(), weight.data(), bias_data, out.data(), rows,
                                   out_features, in)) {
    const auto w = matrix(weight.data(), out_features, in);
    detail::parallel_rows(rows, macs, [&](int64_t r0, int64_t r1) {
      auto y = matrix(out.data() + r0 * out_features, r1 - r0, out_features);
      const auto product = matrix(x.data() + r0 * in, r1 - r0, in) * w.transpose();
      if (bias_data != nullptr) {
        y.rowwise() = detail::row_vector(bias_data, out_features);
        y.noalias() += product;
      } else {
        y.noalias() = product;
      }
    });
  }
  auto backward = [rows, in, out_features, macs, panel](TensorImpl& output, const auto& inputs) {
    const float* g = output.grad.data();
    const float* xd = inputs[0]->data.data();
    const float* wd = inputs[1]->data.data();
    if (float* gx = detail::grad_target(*inputs[0])) {
      // gx += g W: A = g (rows, out), B = W (out, in).
      detail::parallel_rows(rows, macs, [&](int64_t r0, int64_t r1) {
        if (panel) {
          detail::panel_gemm(r1 - r0, in, out_features, g + r0 * out_features, out_features, 1, wd,
                             in, gx + r0 * in, in);
        } else {
          matrix(gx + r0 * in, r1 - r0, in).noalias() +=
              matrix(g + r0 * out_features, r1 - r0, out_features) * matrix(wd, out_features, in);
        }
      });
    }
    if (float* gw = detail::grad_target(*inputs[1])) {
      // gw += g^T x: A = g^T read through strides (A(o, r) = g[r * out + o]), B = x (rows, in).
      const auto g_all = matrix(g, rows, out_features);
      detail::parallel_rows(out_features, macs, [&](int64_t o0, int64_t o1) {
        if (panel) {
          detail::panel_gemm(o1 - o0, in, rows, g + o0, 1, out_features, xd, in, gw + o0 * in, in);
        } else {
          matrix(gw + o0 * in, o1 - o0, in).noalias() +=
              g_all.middleCols(o0, o1 - o0).transpose() * matrix(xd, rows, in);
        }
      });
    }
    if (inputs.size() > 2) {
      if (float* gb = detail::grad_target(*inputs[2])) {
        matrix(gb, 1, out_features) += matrix(g, rows, out_features).colwise().sum();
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
