#include "distill_pipeline/diffusion_eval_policy.hpp"

namespace distill_pipeline {

DiffusionEvalPolicy::DiffusionEvalPolicy(
    std::unique_ptr<ddpm_policy::RecedingHorizonExecutor> executor)
    : executor_(std::move(executor)) {}

Eigen::VectorXd DiffusionEvalPolicy::act(const Eigen::VectorXd& observation) {
  const Eigen::VectorXf action = executor_->act(observation.cast<float>());
  return action.cast<double>().cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace distill_pipeline
