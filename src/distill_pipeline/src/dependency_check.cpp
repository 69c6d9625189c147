#include "distill_pipeline/dependency_check.hpp"

#include "ddpm_policy/dependency_check.hpp"
#include "eval/dependency_check.hpp"
#include "nn_core/dependency_check.hpp"
#include "ppo/dependency_check.hpp"

namespace distill_pipeline {
double workspace_link_check() {
  return nn_core::eigen_matmul_trace_check() + ppo::nn_core_link_check() +
         ddpm_policy::nn_core_link_check() + eval::assistive_sim_link_check();
}
}  // namespace distill_pipeline
