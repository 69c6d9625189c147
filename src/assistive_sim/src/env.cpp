#include "assistive_sim/env.hpp"

#include <stdexcept>

namespace assistive_sim {

namespace {

template <typename Named>
double value_named(const std::vector<Named>& entries, const std::string& name, const char* what) {
  for (const Named& entry : entries) {
    if (name == entry.name) return entry.value;
  }
  throw std::invalid_argument(std::string("StepInfo: no ") + what + " named '" + name + "'");
}

}  // namespace

double StepInfo::term(const std::string& name) const {
  return value_named(reward_terms, name, "reward term");
}

double StepInfo::counter(const std::string& name) const {
  return value_named(counters, name, "counter");
}

Env::Env(std::unique_ptr<Task> task, const EnvConfig& config)
    : task_(std::move(task)), config_(config) {
  if (!task_) throw std::invalid_argument("Env: task must not be null");
  if (config.max_steps <= 0) {
    throw std::invalid_argument("Env: config.max_steps must be > 0 (got " +
                                std::to_string(config.max_steps) + ")");
  }
}

Env Env::make(const std::string& task_name, const EnvConfig& config) {
  return Env(task_factory(task_name)(), config);
}

Bounds Env::observation_bounds() const {
  return {Eigen::VectorXd::Constant(observation_size(), -1e9),
          Eigen::VectorXd::Constant(observation_size(), 1e9)};
}

Bounds Env::action_bounds() const {
  return {Eigen::VectorXd::Constant(action_size(), -1.0),
          Eigen::VectorXd::Constant(action_size(), 1.0)};
}

Eigen::VectorXd Env::reset(std::uint64_t seed) {
  Eigen::VectorXd observation;
  reset(seed, observation);
  return observation;
}

void Env::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  task_->reset(seed, observation);
  steps_ = 0;
  running_ = true;
}

StepResult Env::step(const Eigen::VectorXd& action) {
  StepResult result;
  step(action, result);
  return result;
}

void Env::step(const Eigen::VectorXd& action, StepResult& result) {
  if (!running_) {
    throw std::logic_error("Env '" + task_name() +
                           "': step() needs reset() first (at start or after an episode ended)");
  }
  if (action.size() != action_size()) {
    throw std::invalid_argument("Env '" + task_name() + "': action: wrong size: expected " +
                                std::to_string(action_size()) + ", got " +
                                std::to_string(action.size()));
  }
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument("Env '" + task_name() + "': action[" + std::to_string(i) +
                                  "] must be finite (got " + std::to_string(action[i]) + ")");
    }
  }
  result.reward = task_->step(action, result.observation, result.info);
  ++steps_;
  result.terminated = config_.terminate_on_success && result.info.success;
  result.truncated = !result.terminated && steps_ >= config_.max_steps;
  running_ = !(result.terminated || result.truncated);
}

}  // namespace assistive_sim
