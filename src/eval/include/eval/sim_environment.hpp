#pragma once
// assistive_sim's gym-like Env seen as an eval::Environment: the success predicate, the force on
// the human and the task's counters (food spilled, targets cleaned) become the episode's measures.
#include "assistive_sim/env.hpp"
#include "eval/environment.hpp"

namespace eval {

class SimEnvironment : public Environment {
 public:
  explicit SimEnvironment(assistive_sim::Env env);

  Eigen::VectorXd reset(std::uint64_t seed) override;
  /// Reports the task's counters (assistive_sim::StepInfo::counters) as task_counters.
  StepOutcome step(const Eigen::VectorXd& action) override;
  /// The task's scene (assistive_sim::Task::scene_view).
  assistive_sim::SceneView scene_view() const override { return env_.task().scene_view(); }
  const assistive_sim::Env& env() const { return env_; }

 private:
  assistive_sim::Env env_;
  assistive_sim::StepResult result_;  // reused from step to step
};

}  // namespace eval
