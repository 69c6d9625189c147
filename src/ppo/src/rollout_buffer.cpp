#include "ppo/rollout_buffer.hpp"

namespace ppo {

RolloutBuffer::RolloutBuffer(std::size_t num_steps_, std::size_t num_envs_, std::size_t obs_dim_,
                             std::size_t act_dim_)
    : num_steps(num_steps_),
      num_envs(num_envs_),
      obs_dim(obs_dim_),
      act_dim(act_dim_),
      observations(size() * obs_dim),
      actions(size() * act_dim),
      log_probs(size()),
      values(size()),
      rewards(size()),
      next_values(size()),
      terminated(size()),
      truncated(size()),
      advantages(size()),
      returns(size()) {}

}  // namespace ppo
