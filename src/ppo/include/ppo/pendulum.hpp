#pragma once
// Gymnasium's Pendulum-v1 (classic_control/pendulum.py, gymnasium 0.29.1) with its registry time
// limit of 200 steps: swing a pendulum up and hold it upright with a bounded torque.
#include "ppo/env.hpp"

namespace ppo {

class Pendulum final : public Env {
 public:
  static constexpr double kGravity = 10.0;  // gymnasium default g
  static constexpr double kMass = 1.0;
  static constexpr double kLength = 1.0;
  static constexpr double kDt = 0.05;
  static constexpr double kMaxSpeed = 8.0;
  static constexpr double kMaxTorque = 2.0;

  explicit Pendulum(std::size_t max_episode_steps = 200);  // gymnasium registry limit

  const Box& observation_space() const override { return observation_space_; }
  const Box& action_space() const override { return action_space_; }
  void reset(std::uint64_t seed, std::vector<float>& observation) override;
  void step(const std::vector<float>& action, StepResult& result) override;

  /// Sets the state (angle from upright in rad, angular velocity); for tests.
  void set_state(double theta, double theta_dot);
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }

 private:
  void observe(std::vector<float>& observation) const;

  Box observation_space_;
  Box action_space_;
  std::size_t max_episode_steps_;
  std::size_t steps_ = 0;
  double theta_ = 0.0;      // angle, 0 = upright; written by reset() and step()
  double theta_dot_ = 0.0;  // angular velocity in rad/s, within +-kMaxSpeed
};

/// ((x + pi) mod 2 pi) - pi with Python's sign convention, i.e. into [-pi, pi).
double angle_normalize(double x);

}  // namespace ppo
