#include "nn_core/distributions.hpp"

#include <cmath>
#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

namespace {
const float kHalfLog2Pi = static_cast<float>(0.5 * std::log(2.0 * M_PI));

/// log_std's row for batch row `b`: the same row for a (act) parameter, row b for (batch, act).
inline const float* row_of(const float* log_std, bool per_row, int64_t b, int64_t act) {
  return per_row ? log_std + b * act : log_std;
}
}  // namespace

DiagGaussian::DiagGaussian(Tensor mean, Tensor log_std)
    : mean_(std::move(mean)), log_std_(std::move(log_std)) {
  detail::require_defined("DiagGaussian", mean_);
  detail::require_defined("DiagGaussian", log_std_);
  const bool shared = log_std_.dim() == 1 && mean_.dim() == 2 && log_std_.size(0) == mean_.size(1);
  if (mean_.dim() != 2 || (!shared && log_std_.shape() != mean_.shape())) {
    throw std::invalid_argument(
        "DiagGaussian: mean must be (batch, act) and log_std (act) or "
        "(batch, act); got mean " +
        mean_.shape().str() + ", log_std " + log_std_.shape().str());
  }
}

Tensor DiagGaussian::log_prob(const Tensor& value) const {
  detail::require_defined("DiagGaussian::log_prob", value);
  if (value.shape() != mean_.shape()) {
    throw std::invalid_argument("DiagGaussian::log_prob: value must have the mean's shape " +
                                mean_.shape().str() + ", got " + value.shape().str());
  }
  const int64_t batch = mean_.size(0);
  const int64_t act = mean_.size(1);
  const bool per_row = log_std_.dim() == 2;
  Tensor out = detail::empty_like_shape(Shape{batch});
  const float* mu = mean_.data();
  const float* ls = log_std_.data();
  const float* v = value.data();
  for (int64_t b = 0; b < batch; ++b) {
    const float* lsb = row_of(ls, per_row, b, act);
    float total = 0.0f;
    for (int64_t a = 0; a < act; ++a) {
      const float z = (v[b * act + a] - mu[b * act + a]) * std::exp(-lsb[a]);
      total += -0.5f * z * z - lsb[a] - kHalfLog2Pi;
    }
    out.data()[b] = total;
  }
  detail::record(
      out,
      [batch, act, per_row](TensorImpl& output, const auto& inputs) {
        const float* mu = inputs[0]->data.data();
        const float* ls = inputs[1]->data.data();
        const float* v = inputs[2]->data.data();
        float* g_mu = detail::grad_target(*inputs[0]);
        float* g_ls = detail::grad_target(*inputs[1]);
        float* g_v = detail::grad_target(*inputs[2]);
        for (int64_t b = 0; b < batch; ++b) {
          const float g = output.grad[b];
          const float* lsb = row_of(ls, per_row, b, act);
          for (int64_t a = 0; a < act; ++a) {
            const int64_t i = b * act + a;
            const float inv_std = std::exp(-lsb[a]);
            const float z = (v[i] - mu[i]) * inv_std;
            // d/dmu = z / std, d/dvalue = -z / std, d/dlog_std = z^2 - 1
            if (g_mu != nullptr) g_mu[i] += g * z * inv_std;
            if (g_v != nullptr) g_v[i] -= g * z * inv_std;
            if (g_ls != nullptr) g_ls[(per_row ? b * act : 0) + a] += g * (z * z - 1.0f);
          }
        }
      },
      mean_, log_std_, value);
  return out;
}

Tensor DiagGaussian::entropy() const {
  const int64_t batch = mean_.size(0);
  const int64_t act = mean_.size(1);
  const bool per_row = log_std_.dim() == 2;
  Tensor out = detail::empty_like_shape(Shape{batch});
  for (int64_t b = 0; b < batch; ++b) {
    const float* lsb = row_of(log_std_.data(), per_row, b, act);
    float total = 0.0f;
    for (int64_t a = 0; a < act; ++a) total += 0.5f + kHalfLog2Pi + lsb[a];
    out.data()[b] = total;
  }
  detail::record(
      out,
      [batch, act, per_row](TensorImpl& output, const auto& inputs) {
        float* g_ls = detail::grad_target(*inputs[0]);
        for (int64_t b = 0; b < batch; ++b) {
          for (int64_t a = 0; a < act; ++a) g_ls[(per_row ? b * act : 0) + a] += output.grad[b];
        }
      },
      log_std_);
  return out;
}

Tensor DiagGaussian::sample(Generator& generator) const {
  const int64_t batch = mean_.size(0);
  const int64_t act = mean_.size(1);
  const bool per_row = log_std_.dim() == 2;
  Tensor out = detail::empty_like_shape(mean_.shape());
  for (int64_t b = 0; b < batch; ++b) {
    const float* lsb = row_of(log_std_.data(), per_row, b, act);
    for (int64_t a = 0; a < act; ++a) {
      out.data()[b * act + a] = mean_.data()[b * act + a] + std::exp(lsb[a]) * generator.normal();
    }
  }
  return out;
}

}  // namespace nn_core
