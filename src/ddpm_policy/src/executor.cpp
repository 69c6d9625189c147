#include "ddpm_policy/executor.hpp"

#include <stdexcept>
#include <string>

namespace ddpm_policy {

RecedingHorizonExecutor::RecedingHorizonExecutor(std::shared_ptr<ActionPlanner> planner,
                                                 const ExecutionHorizon& horizon)
    : planner_(std::move(planner)), horizon_(horizon) {
  if (!planner_) throw std::invalid_argument("RecedingHorizonExecutor: planner is null");
  if (horizon.obs_steps < 1 || horizon.action_steps < 1 ||
      horizon.obs_steps - 1 + horizon.action_steps > horizon.horizon) {
    throw std::invalid_argument(
        "RecedingHorizonExecutor: need obs_steps >= 1, action_steps >= 1 and obs_steps - 1 + "
        "action_steps <= horizon (got obs_steps " +
        std::to_string(horizon.obs_steps) + ", horizon " + std::to_string(horizon.horizon) +
        ", action_steps " + std::to_string(horizon.action_steps) + ")");
  }
}

void RecedingHorizonExecutor::reset(std::uint64_t seed) {
  rng_ = Rng(seed);
  started_ = true;
  steps_ = 0;
  plans_ = 0;
  history_.clear();
  pending_.clear();
  last_plan_.resize(0, 0);
  last_plan_history_.resize(0, 0);
}

Eigen::VectorXf RecedingHorizonExecutor::act(const Eigen::VectorXf& observation) {
  if (!started_) throw std::logic_error("RecedingHorizonExecutor::act called before reset()");
  if (observation.size() != planner_->obs_dim()) {
    throw std::invalid_argument("RecedingHorizonExecutor::act: observation has " +
                                std::to_string(observation.size()) + " entries, expected " +
                                std::to_string(planner_->obs_dim()));
  }
  if (!observation.allFinite()) {
    throw std::invalid_argument("RecedingHorizonExecutor::act: observation at step " +
                                std::to_string(steps_) + " contains NaN or infinity");
  }
  if (history_.empty()) history_.assign(horizon_.obs_steps, observation);
  history_.pop_front();
  history_.push_back(observation);

  if (pending_.empty()) {
    last_plan_history_.resize(horizon_.obs_steps, observation.size());
    for (int k = 0; k < horizon_.obs_steps; ++k) last_plan_history_.row(k) = history_[k];
    last_plan_ = planner_->plan(last_plan_history_, rng_);
    if (last_plan_.rows() != horizon_.horizon || last_plan_.cols() != planner_->action_dim()) {
      throw std::logic_error(
          "RecedingHorizonExecutor: planner returned a (" + std::to_string(last_plan_.rows()) +
          ", " + std::to_string(last_plan_.cols()) + ") plan, expected (" +
          std::to_string(horizon_.horizon) + ", " + std::to_string(planner_->action_dim()) + ")");
    }
    const int first = horizon_.obs_steps - 1;
    for (int k = first; k < first + horizon_.action_steps; ++k) {
      pending_.push_back(last_plan_.row(k).transpose());
    }
    ++plans_;
  }
  Eigen::VectorXf action = pending_.front();
  pending_.pop_front();
  ++steps_;
  return action;
}

}  // namespace ddpm_policy
