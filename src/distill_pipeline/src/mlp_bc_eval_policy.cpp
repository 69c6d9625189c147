#include "distill_pipeline/mlp_bc_eval_policy.hpp"

namespace distill_pipeline {

Eigen::VectorXd MlpBcEvalPolicy::act(const Eigen::VectorXd& observation) {
  const Eigen::VectorXf action = policy_.act(observation.cast<float>());
  return action.cast<double>().cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace distill_pipeline
