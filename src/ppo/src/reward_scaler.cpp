#include "ppo/reward_scaler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ppo {

RewardScaler::RewardScaler(std::size_t num_envs, bool enabled, double gamma, double clip,
                           double epsilon)
    : enabled_(enabled),
      gamma_(gamma),
      clip_(clip),
      epsilon_(epsilon),
      stats_(1),
      returns_(num_envs, 0.0) {}

void RewardScaler::scale(const std::vector<double>& rewards,
                         const std::vector<unsigned char>& episode_ended, std::vector<float>& out) {
  const std::size_t n = returns_.size();
  if (rewards.size() != n || episode_ended.size() != n)
    throw std::invalid_argument("RewardScaler::scale: expected " + std::to_string(n) +
                                " rewards and end flags, got " + std::to_string(rewards.size()) +
                                " and " + std::to_string(episode_ended.size()));
  out.resize(n);
  if (!enabled_) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(rewards[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) returns_[i] = returns_[i] * gamma_ + rewards[i];
  stats_.update(returns_.data(), n);
  const double inv_std = 1.0 / std::sqrt(stats_.var()[0] + epsilon_);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<float>(std::clamp(rewards[i] * inv_std, -clip_, clip_));
    if (episode_ended[i]) returns_[i] = 0.0;
  }
}

void RewardScaler::restore(const RunningMeanStd& stats, std::vector<double> returns) {
  if (stats.size() != 1 || returns.size() != returns_.size())
    throw std::invalid_argument(
        "RewardScaler::restore: expected 1 statistic and " + std::to_string(returns_.size()) +
        " returns, got " + std::to_string(stats.size()) + " and " + std::to_string(returns.size()));
  stats_ = stats;
  returns_ = std::move(returns);
}

}  // namespace ppo
