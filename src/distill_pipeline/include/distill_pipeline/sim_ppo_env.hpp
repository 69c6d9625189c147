#pragma once
// Adapter: an assistive_sim task as a ppo::Env. Info carries "success" (0/1, feeds PPO's success
// statistics and the trajectory hook) and the task's counters (assistive_sim::StepInfo::counters,
// e.g. "water_in_mouth"), whose values at the episodes' ends PPO's training log summarises. The
// force on the person is a per-step measure and stays with the eval stage, which has every step.
#include <string>

#include "assistive_sim/env.hpp"
#include "ppo/env.hpp"

namespace distill_pipeline {

class SimPpoEnv : public ppo::Env {
 public:
  explicit SimPpoEnv(assistive_sim::Env env);

  const ppo::Box& observation_space() const override { return observation_space_; }
  const ppo::Box& action_space() const override { return action_space_; }
  void reset(std::uint64_t seed, std::vector<float>& observation) override;
  void step(const std::vector<float>& action, ppo::StepResult& result) override;

 private:
  assistive_sim::Env env_;
  ppo::Box observation_space_;
  ppo::Box action_space_;
  Eigen::VectorXd action_;            // scratch: the action in double
  assistive_sim::StepResult result_;  // scratch: reused from step to step
};

/// Makes SimPpoEnv instances of `task` that share its descriptions. Throws std::invalid_argument
/// naming the registered tasks if `task` is unknown.
ppo::EnvFactory sim_ppo_env_factory(const std::string& task,
                                    const assistive_sim::EnvConfig& config);

}  // namespace distill_pipeline
