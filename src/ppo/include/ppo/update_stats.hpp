#pragma once
// What one PPO update reports: the row of the training log.
#include <cstdint>
#include <string>
#include <vector>

namespace ppo {

/// One info value of the env (e.g. a task's count of delivered items), as the last steps of the
/// episodes that finished during an update reported it.
struct EpisodeEndInfo {
  std::string key;
  std::int64_t episodes = 0;  // episodes whose last step reported the key
  double mean = 0.0;          // over those episodes
  double max = 0.0;
};

struct UpdateStats {
  std::int64_t iteration = 0;           // 1-based update index
  std::int64_t env_steps = 0;           // env steps so far, all sub-envs together
  std::int64_t episodes = 0;            // episodes finished so far
  std::int64_t episodes_in_update = 0;  // episodes finished during this rollout
  double mean_return = 0.0;             // raw return of those episodes (NaN if none)
  double mean_length = 0.0;             // their mean length (NaN if none)
  double success_rate = 0.0;            // fraction with nonzero "success" (NaN if none reported)
  double learning_rate = 0.0;
  double policy_loss = 0.0;  // of the last minibatch, as CleanRL logs
  double value_loss = 0.0;
  double entropy = 0.0;
  double approx_kl = 0.0;           // mean((ratio - 1) - log ratio), last minibatch
  double clip_fraction = 0.0;       // fraction of |ratio - 1| > clip_coef over all minibatches
  double explained_variance = 0.0;  // 1 - Var(returns - values) / Var(returns)
  double steps_per_second = 0.0;    // env steps per wall second since training started
  std::int64_t epochs_run = 0;      // fewer than update_epochs when the KL early stop fired
  std::vector<EpisodeEndInfo> episode_end_info;  // every info key but "success", first seen first
};

}  // namespace ppo
