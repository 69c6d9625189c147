#pragma once
// Receding-horizon control (Diffusion Policy's MultiStepWrapper + predict_action): keep the last
// To observations, plan Tp actions, execute Ta of them starting at plan index To-1, then replan.
#include <cstdint>
#include <deque>
#include <memory>

#include "ddpm_policy/matrix.hpp"
#include "ddpm_policy/random.hpp"

namespace ddpm_policy {

/// Turns an observation history into a plan (the diffusion policy, or a script in tests).
class ActionPlanner {
 public:
  virtual ~ActionPlanner() = default;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  /// obs_history: (To, Do) raw observations, oldest first; returns (Tp, Da) raw actions.
  virtual RowMatrix plan(const RowMatrix& obs_history, Rng& rng) = 0;
};

/// How many steps are observed, planned and executed.
struct ExecutionHorizon {
  int obs_steps = 2;     ///< To (DP PushT)
  int horizon = 16;      ///< Tp (DP PushT)
  int action_steps = 8;  ///< Ta (DP PushT)
};

class RecedingHorizonExecutor {
 public:
  /// Throws std::invalid_argument unless To >= 1, Ta >= 1 and To - 1 + Ta <= Tp.
  RecedingHorizonExecutor(std::shared_ptr<ActionPlanner> planner, const ExecutionHorizon& horizon);

  /// Starts an episode: clears the history and pending actions, reseeds the sampling generator.
  void reset(std::uint64_t seed);
  /// Records `observation` (Do) and returns the action (Da) to apply now. The first call after
  /// reset() fills the history with `observation` repeated To times. Replans when no planned
  /// action is pending. Throws std::logic_error before reset(), std::invalid_argument on a wrong
  /// size or a non-finite observation.
  Eigen::VectorXf act(const Eigen::VectorXf& observation);

  const ExecutionHorizon& horizon() const { return horizon_; }
  /// Steps acted since reset().
  int steps() const { return steps_; }
  /// Plans made since reset().
  int plans() const { return plans_; }
  /// Actions of the current plan still to execute.
  int pending_actions() const { return static_cast<int>(pending_.size()); }
  /// The latest full plan, (Tp, Da); empty before the first plan.
  const RowMatrix& last_plan() const { return last_plan_; }
  /// The history the latest plan was conditioned on, (To, Do).
  const RowMatrix& last_plan_history() const { return last_plan_history_; }

 private:
  std::shared_ptr<ActionPlanner> planner_;
  ExecutionHorizon horizon_;
  Rng rng_{0};
  bool started_ = false;
  int steps_ = 0;
  int plans_ = 0;
  std::deque<Eigen::VectorXf> history_;  // the last To observations, oldest first
  std::deque<Eigen::VectorXf> pending_;  // planned actions not executed yet
  RowMatrix last_plan_;
  RowMatrix last_plan_history_;
};

}  // namespace ddpm_policy
