#include "ddpm_policy/noise_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddpm_policy {
namespace {

void require_timesteps(int num_timesteps) {
  if (num_timesteps < 2) {
    throw std::invalid_argument("noise schedule: num_timesteps must be >= 2 (got " +
                                std::to_string(num_timesteps) + ")");
  }
}

}  // namespace

NoiseSchedule::NoiseSchedule(std::vector<double> betas) : betas_(std::move(betas)) {
  alpha_bars_.resize(betas_.size());
  double product = 1.0;
  for (std::size_t i = 0; i < betas_.size(); ++i) {
    product *= 1.0 - betas_[i];
    alpha_bars_[i] = product;
  }
}

NoiseSchedule NoiseSchedule::squaredcos_cap_v2(int num_timesteps) {
  require_timesteps(num_timesteps);
  const double pi = std::acos(-1.0);
  const auto g = [pi](double u) {
    const double c = std::cos((u + 0.008) / 1.008 * pi / 2.0);
    return c * c;
  };
  constexpr double kMaxBeta = 0.999;
  std::vector<double> betas(num_timesteps);
  for (int i = 0; i < num_timesteps; ++i) {
    const double u0 = static_cast<double>(i) / num_timesteps;
    const double u1 = static_cast<double>(i + 1) / num_timesteps;
    betas[i] = std::min(1.0 - g(u1) / g(u0), kMaxBeta);
  }
  return NoiseSchedule(std::move(betas));
}

NoiseSchedule NoiseSchedule::linear(int num_timesteps, double beta_start, double beta_end) {
  require_timesteps(num_timesteps);
  if (!(beta_start > 0.0 && beta_start <= beta_end && beta_end < 1.0)) {
    throw std::invalid_argument(
        "noise schedule: linear betas need 0 < beta_start <= beta_end < 1 (got beta_start " +
        std::to_string(beta_start) + ", beta_end " + std::to_string(beta_end) + ")");
  }
  std::vector<double> betas(num_timesteps);
  for (int i = 0; i < num_timesteps; ++i) {
    betas[i] = beta_start + (beta_end - beta_start) * i / (num_timesteps - 1);
  }
  return NoiseSchedule(std::move(betas));
}

NoiseSchedule NoiseSchedule::from_config(const Config& config) {
  switch (config.beta_schedule) {
    case BetaSchedule::kLinear:
      return linear(config.train_timesteps, config.beta_start, config.beta_end);
    case BetaSchedule::kSquaredCosCapV2:
      break;
  }
  return squaredcos_cap_v2(config.train_timesteps);
}

double NoiseSchedule::posterior_variance(int t) const {
  const double variance = (1.0 - alpha_bar_prev(t)) / (1.0 - alpha_bar(t)) * beta(t);
  return std::max(variance, 1e-20);
}

RowMatrix NoiseSchedule::add_noise(const RowMatrix& x0, const RowMatrix& noise,
                                   const std::vector<int>& timesteps) const {
  if (x0.rows() != noise.rows() || x0.cols() != noise.cols()) {
    throw std::invalid_argument("add_noise: noise shape (" + std::to_string(noise.rows()) + ", " +
                                std::to_string(noise.cols()) + ") differs from x0 shape (" +
                                std::to_string(x0.rows()) + ", " + std::to_string(x0.cols()) + ")");
  }
  const auto batch = static_cast<Eigen::Index>(timesteps.size());
  if (batch == 0 || x0.rows() % batch != 0) {
    throw std::invalid_argument("add_noise: x0 rows (" + std::to_string(x0.rows()) +
                                ") must be a positive multiple of the batch size (" +
                                std::to_string(batch) + ")");
  }
  const Eigen::Index rows_per_sample = x0.rows() / batch;
  RowMatrix noisy(x0.rows(), x0.cols());
  for (Eigen::Index b = 0; b < batch; ++b) {
    const int t = timesteps[b];
    if (t < 0 || t >= num_timesteps()) {
      throw std::invalid_argument("add_noise: timestep " + std::to_string(t) + " outside [0, " +
                                  std::to_string(num_timesteps()) + ")");
    }
    const auto signal = static_cast<float>(std::sqrt(alpha_bar(t)));
    const auto spread = static_cast<float>(std::sqrt(1.0 - alpha_bar(t)));
    noisy.middleRows(b * rows_per_sample, rows_per_sample) =
        signal * x0.middleRows(b * rows_per_sample, rows_per_sample) +
        spread * noise.middleRows(b * rows_per_sample, rows_per_sample);
  }
  return noisy;
}

}  // namespace ddpm_policy
