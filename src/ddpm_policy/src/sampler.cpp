#include "ddpm_policy/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddpm_policy {
namespace {

void require_timestep(const NoiseSchedule& schedule, int t, const char* what) {
  if (t < 0 || t >= schedule.num_timesteps()) {
    throw std::invalid_argument(std::string(what) + ": timestep " + std::to_string(t) +
                                " outside [0, " + std::to_string(schedule.num_timesteps()) + ")");
  }
}

void require_same_shape(const RowMatrix& a, const RowMatrix& b, const char* what) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw std::invalid_argument(std::string(what) + ": eps_hat shape (" + std::to_string(a.rows()) +
                                ", " + std::to_string(a.cols()) + ") differs from x_t shape (" +
                                std::to_string(b.rows()) + ", " + std::to_string(b.cols()) + ")");
  }
}

}  // namespace

void require_noise_scale(float noise_scale, const std::string& where) {
  if (!(noise_scale >= 0.0f) || !std::isfinite(noise_scale)) {
    throw std::invalid_argument(where + ": noise_scale must be finite and >= 0 (got " +
                                std::to_string(noise_scale) + ")");
  }
}

RowMatrix predict_original(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t,
                           const RowMatrix& x_t, bool clip_sample) {
  require_timestep(schedule, t, "predict_original");
  require_same_shape(eps_hat, x_t, "predict_original");
  const double abar = schedule.alpha_bar(t);
  const auto inv_signal = static_cast<float>(1.0 / std::sqrt(abar));
  const auto spread = static_cast<float>(std::sqrt(1.0 - abar));
  RowMatrix x0 = (x_t - spread * eps_hat) * inv_signal;
  if (clip_sample) x0 = x0.unaryExpr([](float v) { return std::clamp(v, -1.0f, 1.0f); });
  return x0;
}

RowMatrix ddpm_step(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t,
                    const RowMatrix& x_t, bool clip_sample, Rng& rng, float noise_scale) {
  const RowMatrix x0 = predict_original(schedule, eps_hat, t, x_t, clip_sample);
  const double abar = schedule.alpha_bar(t);
  const double abar_prev = schedule.alpha_bar_prev(t);
  const auto x0_coef = static_cast<float>(std::sqrt(abar_prev) * schedule.beta(t) / (1.0 - abar));
  const auto xt_coef =
      static_cast<float>(std::sqrt(schedule.alpha(t)) * (1.0 - abar_prev) / (1.0 - abar));
  RowMatrix previous = x0_coef * x0 + xt_coef * x_t;
  if (t > 0) {
    const auto sigma = static_cast<float>(std::sqrt(schedule.posterior_variance(t)));
    previous += (noise_scale * sigma) * standard_normal(x_t.rows(), x_t.cols(), rng);
  }
  return previous;
}

RowMatrix ddim_step(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t, int prev_t,
                    const RowMatrix& x_t, bool clip_sample) {
  if (prev_t >= t) {
    throw std::invalid_argument("ddim_step: prev_t (" + std::to_string(prev_t) +
                                ") must be below t (" + std::to_string(t) + ")");
  }
  const RowMatrix x0 = predict_original(schedule, eps_hat, t, x_t, clip_sample);
  const double abar_prev = prev_t >= 0 ? schedule.alpha_bar(prev_t) : 1.0;
  return static_cast<float>(std::sqrt(abar_prev)) * x0 +
         static_cast<float>(std::sqrt(1.0 - abar_prev)) * eps_hat;
}

std::vector<int> ddim_timesteps(int num_train_timesteps, int inference_steps) {
  if (inference_steps < 1 || inference_steps > num_train_timesteps) {
    throw std::invalid_argument("ddim_timesteps: inference_steps must be in [1, " +
                                std::to_string(num_train_timesteps) + "] (got " +
                                std::to_string(inference_steps) + ")");
  }
  const int stride = num_train_timesteps / inference_steps;
  std::vector<int> timesteps(inference_steps);
  for (int i = 0; i < inference_steps; ++i) timesteps[i] = (inference_steps - 1 - i) * stride;
  return timesteps;
}

RowMatrix sample(const NoiseSchedule& schedule, NoisePredictor& predictor, const RowMatrix& cond,
                 const SampleRequest& request, Rng& rng) {
  if (request.batch < 1 || request.horizon < 1 || request.action_dim < 1) {
    throw std::invalid_argument(
        "sample: batch, horizon and action_dim must be >= 1 (got " + std::to_string(request.batch) +
        ", " + std::to_string(request.horizon) + ", " + std::to_string(request.action_dim) + ")");
  }
  if (cond.rows() % request.batch != 0) {
    throw std::invalid_argument("sample: cond rows (" + std::to_string(cond.rows()) +
                                ") must be a multiple of the batch size (" +
                                std::to_string(request.batch) + ")");
  }
  require_noise_scale(request.noise_scale, "sample");
  RowMatrix x = request.noise_scale *
                standard_normal(static_cast<Eigen::Index>(request.batch) * request.horizon,
                                request.action_dim, rng);
  if (request.kind == SamplerKind::kDdpm) {
    for (int t = schedule.num_timesteps() - 1; t >= 0; --t) {
      x = ddpm_step(schedule, predictor.predict_noise(x, t, cond), t, x, request.clip_sample, rng,
                    request.noise_scale);
    }
    return x;
  }
  const std::vector<int> timesteps =
      ddim_timesteps(schedule.num_timesteps(), request.inference_steps);
  const int stride = schedule.num_timesteps() / request.inference_steps;
  for (const int t : timesteps) {
    x = ddim_step(schedule, predictor.predict_noise(x, t, cond), t, t - stride, x,
                  request.clip_sample);
  }
  return x;
}

}  // namespace ddpm_policy
