#pragma once
// The variance schedule of the forward (noising) process and its derived quantities.
// Index convention of diffusers: t in [0, K) is the paper's step t + 1.
#include <vector>

#include "ddpm_policy/config.hpp"
#include "ddpm_policy/matrix.hpp"

namespace ddpm_policy {

class NoiseSchedule {
 public:
  /// Improved-DDPM cosine schedule: beta[i] = min(1 - g((i+1)/K) / g(i/K), 0.999),
  /// g(u) = cos^2((u + 0.008) / 1.008 * pi / 2) (diffusers squaredcos_cap_v2).
  static NoiseSchedule squaredcos_cap_v2(int num_timesteps);
  /// beta[i] linear from beta_start to beta_end (inclusive), as DDPM's paper.
  static NoiseSchedule linear(int num_timesteps, double beta_start, double beta_end);
  /// The schedule the config names.
  static NoiseSchedule from_config(const Config& config);

  int num_timesteps() const { return static_cast<int>(betas_.size()); }
  double beta(int t) const { return betas_.at(t); }
  double alpha(int t) const { return 1.0 - betas_.at(t); }
  /// prod_{s <= t} alpha(s).
  double alpha_bar(int t) const { return alpha_bars_.at(t); }
  /// alpha_bar(t - 1), and 1 before the first step.
  double alpha_bar_prev(int t) const { return t == 0 ? 1.0 : alpha_bars_.at(t - 1); }
  /// Variance of q(x_{t-1} | x_t, x_0): (1 - abar_prev) / (1 - abar) * beta, at least 1e-20
  /// (fixed_small, as diffusers clamps it).
  double posterior_variance(int t) const;

  /// x_t = sqrt(abar[t]) x0 + sqrt(1 - abar[t]) noise for a batch of sequences: x0 and noise are
  /// (B*rows_per_sample, D); timesteps has B entries.
  RowMatrix add_noise(const RowMatrix& x0, const RowMatrix& noise,
                      const std::vector<int>& timesteps) const;

 private:
  explicit NoiseSchedule(std::vector<double> betas);
  std::vector<double> betas_;
  std::vector<double> alpha_bars_;
};

}  // namespace ddpm_policy
