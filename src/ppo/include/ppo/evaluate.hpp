#pragma once
// Evaluation rollouts of a policy on given reset seeds, one episode per seed.
#include <cstdint>
#include <vector>

#include "ppo/env.hpp"
#include "ppo/policy.hpp"
#include "ppo/trajectory.hpp"

namespace ppo {

struct EvalRequest {
  std::vector<std::uint64_t> seeds;              // one episode per reset seed
  ActionMode mode = ActionMode::kDeterministic;  // the mean action, or sampled ones
  std::uint64_t sampling_seed = 0;  // kStochastic: episode `s` draws its noise from a generator
                                    // seeded mix_seed(sampling_seed, s), whatever the batching
  std::size_t num_envs = 16;        // episodes played side by side (one batched forward pass)
  std::size_t num_threads = 1;      // threads stepping them
};

struct EvalEpisode {
  std::uint64_t seed = 0;
  double episode_return = 0.0;
  std::size_t length = 0;
  bool terminated = false;
  bool has_success = false;
  bool success = false;
};

struct EvalReport {
  std::vector<EvalEpisode> episodes;  // in the order of request.seeds

  double mean_return() const;
  double mean_length() const;
  /// Fraction of successful episodes among those that report success; NaN if none does.
  double success_rate() const;
};

/// Plays every seed of the request to the end with `policy` (whose normaliser is applied, not
/// updated) and calls hook, if set, with each finished episode in completion order.
EvalReport evaluate(Policy& policy, const EnvFactory& make_env, const EvalRequest& request,
                    const TrajectoryHook& hook = {});

/// seeds first, first + 1, ..., first + count - 1: a fixed evaluation set.
std::vector<std::uint64_t> seed_range(std::uint64_t first, std::size_t count);

}  // namespace ppo
