#pragma once
// Reward scaling by the running std of the discounted return (SB3 VecNormalize, gymnasium
// NormalizeReward): G = gamma G + r; r_n = clip(r / sqrt(var(G) + eps), -clip, clip); G = 0 at
// any episode end. No mean subtraction.
#include <cstddef>
#include <vector>

#include "ppo/running_mean_std.hpp"

namespace ppo {

class RewardScaler {
 public:
  /// A disabled scaler passes rewards through unchanged.
  RewardScaler(std::size_t num_envs, bool enabled, double gamma, double clip = 10.0,
               double epsilon = 1e-8);

  bool enabled() const { return enabled_; }
  /// Scales one step of the sub-envs' rewards (num_envs each) into out and updates the
  /// statistics; episode_ended[i] resets sub-env i's return after the step.
  void scale(const std::vector<double>& rewards, const std::vector<unsigned char>& episode_ended,
             std::vector<float>& out);

  const RunningMeanStd& stats() const { return stats_; }
  const std::vector<double>& returns() const { return returns_; }
  /// Restores saved statistics and per-env returns.
  void restore(const RunningMeanStd& stats, std::vector<double> returns);

 private:
  bool enabled_;
  double gamma_;
  double clip_;
  double epsilon_;
  RunningMeanStd stats_;         // of the discounted return
  std::vector<double> returns_;  // (num_envs) running discounted return G
};

}  // namespace ppo
