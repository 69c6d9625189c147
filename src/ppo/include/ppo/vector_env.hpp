#pragma once
// N sub-envs stepped together on a thread pool, with automatic reset and seed-addressable
// episodes. Results do not depend on the number of threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "ppo/env.hpp"
#include "ppo/episode_recorder.hpp"
#include "ppo/thread_pool.hpp"
#include "ppo/trajectory.hpp"

namespace ppo {

/// Reset seed of episode `episode` of sub-env `env_index` in a runner seeded with `seed`.
std::uint64_t episode_seed(std::uint64_t seed, std::size_t env_index, std::uint64_t episode);

class VectorEnv {
 public:
  /// Where every sub-env stands: the episode it plays and the actions applied in it so far.
  /// Restoring replays those actions, which reproduces the state of a deterministic Env.
  struct State {
    std::vector<std::uint64_t> episode_index;         // (num_envs)
    std::vector<std::vector<float>> episode_actions;  // (num_envs) x (steps so far x act_dim)
  };

  /// Builds num_envs envs with make_env; all must share observation and action sizes.
  VectorEnv(const EnvFactory& make_env, std::size_t num_envs, std::uint64_t seed,
            std::size_t num_threads = 1);

  std::size_t num_envs() const { return slots_.size(); }
  std::size_t obs_dim() const { return observation_space_.size(); }
  std::size_t act_dim() const { return action_space_.size(); }
  const Box& observation_space() const { return observation_space_; }
  const Box& action_space() const { return action_space_; }

  /// Every sub-env starts its episode 0.
  void reset();
  /// Steps every sub-env with its row of `actions` (num_envs x act_dim, clipped to the action
  /// bounds here). A sub-env whose episode ends is reset to its next episode at once.
  void step(const std::vector<float>& actions);

  /// (num_envs x obs_dim) the observation each sub-env's policy sees next; after an episode
  /// ended, the first observation of the next one.
  const std::vector<float>& observations() const { return observations_; }
  /// What the last step() produced in sub-env `env_index`; its observation is the one the step
  /// reached (the final observation when the episode ended).
  const StepResult& last_result(std::size_t env_index) const;
  /// Episodes the last step() finished, in sub-env order.
  const std::vector<Trajectory>& finished_episodes() const { return finished_; }
  /// Reset seed of the episode sub-env `env_index` plays now.
  std::uint64_t current_seed(std::size_t env_index) const;

  /// Records observations too and calls hook with each finished episode after step().
  /// Set it before reset() or restore(), so that recorded episodes are complete.
  void set_trajectory_hook(TrajectoryHook hook);

  State state() const;
  /// Resets each sub-env to its episode in `state` and replays the recorded actions.
  void restore(const State& state);

 private:
  struct Slot {
    Slot(std::unique_ptr<Env> env_, EpisodeRecorder recorder_)
        : env(std::move(env_)), recorder(std::move(recorder_)) {}

    std::unique_ptr<Env> env;
    EpisodeRecorder recorder;
    std::uint64_t episode_index = 0;
    std::vector<float> applied_action;  // (act_dim) clipped action of the current step
    StepResult result;
    bool episode_ended = false;  // set by the current step()
    Trajectory finished;         // the episode the current step() ended
  };

  void begin_episode(std::size_t env_index);
  void advance(std::size_t env_index, const float* action);

  std::uint64_t seed_;
  Box observation_space_;
  Box action_space_;
  ThreadPool pool_;
  std::vector<Slot> slots_;
  std::vector<float> observations_;
  std::vector<Trajectory> finished_;
  TrajectoryHook hook_;
};

}  // namespace ppo
