#include "eval/sim_environment.hpp"

namespace eval {

SimEnvironment::SimEnvironment(assistive_sim::Env env) : env_(std::move(env)) {}

Eigen::VectorXd SimEnvironment::reset(std::uint64_t seed) {
  return env_.reset(seed);
}

StepOutcome SimEnvironment::step(const Eigen::VectorXd& action) {
  env_.step(action, result_);
  StepOutcome outcome;
  outcome.observation = result_.observation;
  outcome.reward = result_.reward;
  outcome.terminated = result_.terminated;
  outcome.truncated = result_.truncated;
  outcome.success = result_.info.success;
  outcome.force_on_human = result_.info.force_on_human;
  for (const assistive_sim::TaskCounter& counter : result_.info.counters) {
    outcome.task_counters[counter.name] = counter.value;
  }
  for (const assistive_sim::RewardTerm& term : result_.info.reward_terms) {
    outcome.reward_terms[term.name] = term.value;
  }
  return outcome;
}

}  // namespace eval
