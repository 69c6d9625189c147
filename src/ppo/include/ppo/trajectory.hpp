#pragma once
// One finished episode as seen by the trajectory hook, during training and evaluation.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ppo {

/// A finished episode. Rows are time steps, row-major.
struct Trajectory {
  std::uint64_t seed = 0;     // reset seed: Env::reset(seed) reproduces the initial state
  std::size_t env_index = 0;  // which sub-env of the vectorised runner played it
  std::size_t obs_dim = 0;
  std::size_t act_dim = 0;
  std::vector<float> observations;  // (length x obs_dim) raw observation before each action
  std::vector<float> actions;       // (length x act_dim) actions as applied (clipped to bounds)
  std::vector<float> rewards;       // (length) raw env rewards
  std::vector<float> final_observation;  // (obs_dim) raw observation after the last action
  bool terminated = false;               // ended by the task rather than the time limit
  bool truncated = false;
  bool has_success = false;     // the env reported a "success" info value
  bool success = false;         // "success" info of the last step was nonzero
  double episode_return = 0.0;  // sum of the raw rewards, accumulated in double
  std::vector<std::pair<std::string, double>> final_info;  // the info of the last step

  std::size_t length() const { return rewards.size(); }
};

/// Receives each finished episode, on the thread that drives the runner, in env order.
using TrajectoryHook = std::function<void(const Trajectory&)>;

}  // namespace ppo
