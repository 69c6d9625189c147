#pragma once
// Adapter: the trained PPO policy, stochastic or deterministic, as an eval::Policy.
#include "eval/policy.hpp"
#include "ppo/policy.hpp"

namespace distill_pipeline {

class PpoEvalPolicy : public eval::Policy {
 public:
  /// Takes its own `policy` (each evaluation thread loads one: networks are not shared across
  /// threads). Actions are clipped to [-1, 1], the bounds training applied.
  PpoEvalPolicy(ppo::Policy policy, ppo::ActionMode mode);
  /// Stochastic mode draws the episode's noise from a generator seeded from `seed` alone.
  void reset(std::uint64_t seed) override;
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  ppo::Policy policy_;
  ppo::ActionMode mode_;
  nn_core::Generator generator_;
  std::vector<float> observation_;  // scratch
  std::vector<float> action_;       // scratch
};
}  // namespace distill_pipeline
