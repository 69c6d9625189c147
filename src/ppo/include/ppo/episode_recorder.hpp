#pragma once
// Accumulates one sub-env's current episode into a Trajectory, step by step.
#include <cstdint>
#include <vector>

#include "ppo/env.hpp"
#include "ppo/trajectory.hpp"

namespace ppo {

class EpisodeRecorder {
 public:
  /// keep_observations: also store every observation (needed by a trajectory hook); actions and
  /// rewards are always kept, as resuming replays them.
  EpisodeRecorder(std::size_t env_index, std::size_t obs_dim, std::size_t act_dim,
                  bool keep_observations);

  /// Starts an episode that Env::reset(seed) began with first_observation.
  void begin(std::uint64_t seed, const std::vector<float>& first_observation);
  /// Appends one step: the action as applied and what the env returned.
  void record(const std::vector<float>& applied_action, const StepResult& result);
  /// The episode so far; after a step with terminated or truncated, the finished episode.
  const Trajectory& trajectory() const { return trajectory_; }
  /// Hands over the finished episode and leaves the recorder empty until the next begin().
  Trajectory take() { return std::move(trajectory_); }

 private:
  bool keep_observations_;
  Trajectory trajectory_;
  std::vector<float> current_observation_;  // observation the next action will see
};

}  // namespace ppo
