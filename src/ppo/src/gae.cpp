#include "ppo/gae.hpp"

namespace ppo {

void compute_gae(RolloutBuffer& buffer, double gamma, double gae_lambda) {
  const std::size_t num_envs = buffer.num_envs;
  for (std::size_t e = 0; e < num_envs; ++e) {
    double next_advantage = 0.0;
    for (std::size_t t = buffer.num_steps; t-- > 0;) {
      const std::size_t i = t * num_envs + e;
      const bool ended = buffer.terminated[i] || buffer.truncated[i];
      const double bootstrap = buffer.terminated[i] ? 0.0 : gamma * buffer.next_values[i];
      const double delta = buffer.rewards[i] + bootstrap - buffer.values[i];
      const double advantage = delta + (ended ? 0.0 : gamma * gae_lambda * next_advantage);
      buffer.advantages[i] = static_cast<float>(advantage);
      buffer.returns[i] = static_cast<float>(advantage + buffer.values[i]);
      next_advantage = advantage;
    }
  }
}

}  // namespace ppo
