#pragma once
// Generalised advantage estimation (Schulman et al. 2016) with separate termination and
// truncation, as SB3's RolloutBuffer with its truncation bootstrap:
//   delta_t = r_t + gamma * V(s_{t+1}) * (1 - terminated_t) - V(s_t)
//   A_t     = delta_t + gamma * lambda * (1 - (terminated_t or truncated_t)) * A_{t+1}
//   R_t     = A_t + V(s_t)
// where s_{t+1} is the observation step t reached (the final one when the episode ended).
#include "ppo/rollout_buffer.hpp"

namespace ppo {

/// Fills buffer.advantages and buffer.returns from rewards, values, next_values and the flags.
void compute_gae(RolloutBuffer& buffer, double gamma, double gae_lambda);

}  // namespace ppo
