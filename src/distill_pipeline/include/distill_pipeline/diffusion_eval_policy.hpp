#pragma once
// Adapter: the diffusion policy's receding-horizon executor as an eval::Policy.
#include <memory>

#include "ddpm_policy/executor.hpp"
#include "eval/policy.hpp"

namespace distill_pipeline {

class DiffusionEvalPolicy : public eval::Policy {
 public:
  explicit DiffusionEvalPolicy(std::unique_ptr<ddpm_policy::RecedingHorizonExecutor> executor);
  void reset(std::uint64_t seed) override { executor_->reset(seed); }
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  std::unique_ptr<ddpm_policy::RecedingHorizonExecutor> executor_;
};

}  // namespace distill_pipeline
