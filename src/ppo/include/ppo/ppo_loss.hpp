#pragma once
// The PPO objective of one minibatch, term by term as CleanRL's ppo_continuous_action.py:
//   ratio   = exp(logp_new - logp_old)
//   pg_loss = mean(max(-A * ratio, -A * clamp(ratio, 1 - c, 1 + c)))
//   v_loss  = 0.5 * mean(max((V - R)^2, (V_old + clamp(V - V_old, -c, c) - R)^2))   (clip_vloss)
//           = 0.5 * mean((V - R)^2)                                                  (otherwise)
//   loss    = pg_loss - ent_coef * entropy + vf_coef * v_loss
// with A normalised over the minibatch (torch's unbiased std + 1e-8) when norm_adv is on.
#include <nn_core/tensor.hpp>
#include <vector>

namespace ppo {

struct PpoLossOptions {
  double clip_coef = 0.2;
  bool clip_vloss = true;
  double ent_coef = 0.0;
  double vf_coef = 0.5;
  bool norm_adv = true;
};

/// The rollout's constants for one minibatch, each (B).
struct MinibatchTargets {
  std::vector<float> old_log_probs;
  std::vector<float> advantages;  // raw; normalised inside ppo_loss when norm_adv
  std::vector<float> returns;
  std::vector<float> old_values;
};

struct PpoLoss {
  nn_core::Tensor total;       // scalar to back-propagate
  double policy_loss = 0.0;    // pg_loss
  double value_loss = 0.0;     // v_loss (with its 0.5 factor)
  double entropy = 0.0;        // mean entropy
  double approx_kl = 0.0;      // mean((ratio - 1) - log ratio)
  double clip_fraction = 0.0;  // fraction of |ratio - 1| > clip_coef
};

/// new_log_probs (B), new_values (B) and entropy (scalar or (B)) come from the current networks.
PpoLoss ppo_loss(const nn_core::Tensor& new_log_probs, const nn_core::Tensor& new_values,
                 const nn_core::Tensor& entropy, const MinibatchTargets& targets,
                 const PpoLossOptions& options);

/// (a - mean(a)) / (std(a) + 1e-8) with the unbiased std, in place; needs a.size() >= 2.
void normalize_advantages(std::vector<float>& advantages);

}  // namespace ppo
