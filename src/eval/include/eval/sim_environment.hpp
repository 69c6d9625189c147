#pragma once
// assistive_sim's gym-like Env seen as an eval::Environment: the success predicate, the force on
// the human and the task's particle counters become the episode's risk measures.
#include "assistive_sim/env.hpp"
#include "eval/environment.hpp"

namespace eval {

class SimEnvironment : public Environment {
 public:
  explicit SimEnvironment(assistive_sim::Env env);

  Eigen::VectorXd reset(std::uint64_t seed) override;
  /// Reports task_counters food_in_mouth and food_spilled.
  StepOutcome step(const Eigen::VectorXd& action) override;

 private:
  assistive_sim::Env env_;
  assistive_sim::StepResult result_;  // reused from step to step
};

}  // namespace eval
