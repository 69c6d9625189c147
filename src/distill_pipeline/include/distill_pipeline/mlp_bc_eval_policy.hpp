#pragma once
// Adapter: the MLP behaviour-cloning baseline as an eval::Policy.
#include "ddpm_policy/mlp_bc.hpp"
#include "eval/policy.hpp"

namespace distill_pipeline {

class MlpBcEvalPolicy : public eval::Policy {
 public:
  /// Takes its own `policy` (networks are not shared across evaluation threads).
  explicit MlpBcEvalPolicy(ddpm_policy::MlpBcPolicy policy) : policy_(std::move(policy)) {}
  /// Deterministic and memoryless: nothing to reset.
  void reset(std::uint64_t) override {}
  /// The network's action, clipped to [-1, 1] as the environment clips it.
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  ddpm_policy::MlpBcPolicy policy_;
};

}  // namespace distill_pipeline
