#include "distill_pipeline/ppo_eval_policy.hpp"

#include <algorithm>

#include "ppo/seeding.hpp"

namespace distill_pipeline {

PpoEvalPolicy::PpoEvalPolicy(ppo::Policy policy, ppo::ActionMode mode)
    : policy_(std::move(policy)), mode_(mode), generator_(0) {}

void PpoEvalPolicy::reset(std::uint64_t seed) {
  // A stream of its own, so that the policy's noise is independent of the env's draws from seed.
  generator_ = nn_core::Generator(ppo::mix_seed(seed, 1));
}

Eigen::VectorXd PpoEvalPolicy::act(const Eigen::VectorXd& observation) {
  observation_.assign(observation.data(), observation.data() + observation.size());
  policy_.act(observation_.data(), 1, mode_, generator_, action_);
  Eigen::VectorXd action(action_.size());
  for (std::size_t i = 0; i < action_.size(); ++i) {
    action[i] = std::clamp(static_cast<double>(action_[i]), -1.0, 1.0);
  }
  return action;
}
}  // namespace distill_pipeline
