#pragma once
// One rollout of num_steps x num_envs transitions, stored time-major: index t * num_envs + e.
#include <cstddef>
#include <vector>

namespace ppo {

struct RolloutBuffer {
  RolloutBuffer(std::size_t num_steps, std::size_t num_envs, std::size_t obs_dim,
                std::size_t act_dim);

  std::size_t size() const { return num_steps * num_envs; }

  std::size_t num_steps;
  std::size_t num_envs;
  std::size_t obs_dim;
  std::size_t act_dim;
  std::vector<float> observations;        // (size x obs_dim) normalised observation the policy saw
  std::vector<float> actions;             // (size x act_dim) sampled action, before clipping
  std::vector<float> log_probs;           // (size) log pi_old(action | observation)
  std::vector<float> values;              // (size) V_old(observation)
  std::vector<float> rewards;             // (size) reward after scaling
  std::vector<float> next_values;         // (size) V_old of the observation the step reached; read
                                          // only where the step did not terminate
  std::vector<unsigned char> terminated;  // (size) the step ended the episode: no bootstrap
  std::vector<unsigned char> truncated;   // (size) a time limit cut the episode: bootstrap
  std::vector<float> advantages;          // (size) written by compute_gae()
  std::vector<float> returns;             // (size) advantages + values, written by compute_gae()
};

}  // namespace ppo
