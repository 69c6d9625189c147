#pragma once
// A one-dimensional reaching task for eval's tests: x0 ~ U(-1, 1) from the seed, the action moves
// x by clip(a, -0.1, 0.1), success when |x| < 0.05, reward -|x|, force 20 |a| N, 50-step limit.
#include <algorithm>
#include <cmath>
#include <random>

#include "eval/environment.hpp"
#include "eval/policy.hpp"

namespace eval::test {

class ReachEnvironment : public Environment {
 public:
  static constexpr int kTimeLimit = 50;
  Eigen::VectorXd reset(std::uint64_t seed) override {
    std::mt19937_64 rng(seed);
    x_ = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    steps_ = 0;
    overshoots_ = 0;
    return observation();
  }
  StepOutcome step(const Eigen::VectorXd& action) override {
    const double before = x_;
    x_ += std::clamp(action[0], -0.1, 0.1);
    overshoots_ += (before > 0) != (x_ > 0);
    ++steps_;
    StepOutcome outcome;
    outcome.observation = observation();
    outcome.reward = -std::abs(x_);
    outcome.success = std::abs(x_) < 0.05;
    outcome.terminated = outcome.success;
    outcome.truncated = steps_ >= kTimeLimit;
    outcome.force_on_human = 20.0 * std::abs(action[0]);
    outcome.task_counters["overshoots"] = overshoots_;
    return outcome;
  }

 private:
  Eigen::VectorXd observation() const { return Eigen::VectorXd::Constant(1, x_); }
  double x_ = 0.0;
  int steps_ = 0;
  int overshoots_ = 0;
};

/// a = -gain x plus Gaussian noise of `noise` drawn from the episode seed.
class NoisyProportionalPolicy : public Policy {
 public:
  NoisyProportionalPolicy(double gain, double noise) : gain_(gain), noise_(noise) {}
  void reset(std::uint64_t seed) override { rng_.seed(seed ^ 0x9e3779b97f4a7c15ULL); }
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override {
    return Eigen::VectorXd::Constant(
        1, -gain_ * observation[0] + noise_ * std::normal_distribution<double>()(rng_));
  }

 private:
  double gain_;
  double noise_;
  std::mt19937_64 rng_;
};

}  // namespace eval::test
