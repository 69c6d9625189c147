#pragma once
// What eval evaluates: a closed-loop controller that maps observations to actions.
#include <Eigen/Core>
#include <cstdint>

namespace eval {

/// A policy under evaluation. One instance serves one episode at a time; the runner builds one
/// instance per worker thread, so implementations need not be thread-safe.
class Policy {
 public:
  virtual ~Policy() = default;
  /// Starts an episode. Stochastic policies reseed their generator from `seed`, so an episode
  /// is reproduced by its seed alone; stateful policies (receding-horizon executors) clear history.
  virtual void reset(std::uint64_t seed) = 0;
  /// The action for `observation`, the environment's latest observation.
  virtual Eigen::VectorXd act(const Eigen::VectorXd& observation) = 0;
};

}  // namespace eval
