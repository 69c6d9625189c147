#pragma once
// PPO training (Schulman et al. 2017) as CleanRL's ppo_continuous_action.py lays it out, with
// SB3's truncation bootstrap and VecNormalize-style shared normalisers.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <nn_core/adam.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "ppo/config.hpp"
#include "ppo/env.hpp"
#include "ppo/policy.hpp"
#include "ppo/reward_scaler.hpp"
#include "ppo/rollout_buffer.hpp"
#include "ppo/trajectory.hpp"
#include "ppo/update_stats.hpp"
#include "ppo/vector_env.hpp"

namespace ppo {

/// Thrown when a loss becomes NaN or infinite; carries where it happened.
class Diverged : public std::runtime_error {
 public:
  Diverged(std::int64_t iteration, double loss, const std::string& what);
  std::int64_t iteration;
  double loss;
};

class Trainer {
 public:
  /// Validates the config, builds config.num_envs envs with make_env and fresh networks.
  Trainer(const Config& config, const EnvFactory& make_env);

  /// Receives every finished training episode. Throws std::logic_error once training has
  /// started (after train() or load_checkpoint()), when episodes in progress are not recorded.
  void set_trajectory_hook(TrajectoryHook hook);
  /// Called after every update with its statistics (logging, checkpoints, early stopping).
  void set_update_callback(std::function<void(const UpdateStats&)> callback);

  /// Runs updates until config.num_iterations() are done.
  void train() { train_until(config_.num_iterations()); }
  /// Runs updates until `iteration` updates are done in total (at most num_iterations()).
  void train_until(std::int64_t iteration);

  /// Everything a resumed run needs to continue exactly as this one would: networks, log-std,
  /// normalisers, Adam state, counters, the envs' episodes in progress and the config.
  /// Written at an update boundary (call it between train_until() calls or from the callback).
  void save_checkpoint(const std::string& path) const;
  /// Restores save_checkpoint()'s file; its config must equal this trainer's (num_threads may
  /// differ). Throws std::invalid_argument naming the file and what does not match.
  void load_checkpoint(const std::string& path);

  const Config& config() const { return config_; }
  Policy& policy() { return policy_; }
  const Policy& policy() const { return policy_; }
  std::int64_t iteration() const { return iteration_; }
  std::int64_t env_steps() const { return env_steps_; }
  std::int64_t episodes() const { return episodes_; }

 private:
  struct EpisodeTally {
    std::int64_t count = 0;
    double return_sum = 0.0;
    double length_sum = 0.0;
    std::int64_t with_success = 0;
    std::int64_t successes = 0;
    std::vector<EpisodeEndInfo> end_info;  // mean holds the sum until the update is recorded

    void add(const Trajectory& episode);
  };

  void start();
  void collect_rollout(nn_core::Generator& generator, EpisodeTally& tally);
  void normalize_current_observations();

  Config config_;
  VectorEnv envs_;
  Policy policy_;
  nn_core::Adam optimizer_;
  RewardScaler reward_scaler_;
  RolloutBuffer buffer_;
  std::function<void(const UpdateStats&)> update_callback_;

  bool started_ = false;        // envs reset or restored
  std::int64_t iteration_ = 0;  // updates done
  std::int64_t env_steps_ = 0;
  std::int64_t episodes_ = 0;
  std::vector<float> next_obs_;  // (num_envs x obs_dim) normalised current observations
  std::int64_t session_steps_ = 0;
  std::chrono::steady_clock::time_point session_start_;
};

}  // namespace ppo
