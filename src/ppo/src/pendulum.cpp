#include "ppo/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <nn_core/generator.hpp>

namespace ppo {

double angle_normalize(double x) {
  const double two_pi = 2.0 * M_PI;
  double r = std::fmod(x + M_PI, two_pi);
  if (r < 0.0) r += two_pi;
  return r - M_PI;
}

Pendulum::Pendulum(std::size_t max_episode_steps)
    : observation_space_{{-1.0f, -1.0f, -8.0f}, {1.0f, 1.0f, 8.0f}},
      action_space_{{-2.0f}, {2.0f}},
      max_episode_steps_(max_episode_steps) {}

void Pendulum::reset(std::uint64_t seed, std::vector<float>& observation) {
  nn_core::Generator generator(seed);
  theta_ = -M_PI + 2.0 * M_PI * generator.uniform_double();
  theta_dot_ = -1.0 + 2.0 * generator.uniform_double();
  steps_ = 0;
  observe(observation);
}

void Pendulum::step(const std::vector<float>& action, StepResult& result) {
  const double u = std::clamp(static_cast<double>(action[0]), -kMaxTorque, kMaxTorque);
  const double th = angle_normalize(theta_);
  const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  const double new_theta_dot =
      std::clamp(theta_dot_ + (3.0 * kGravity / (2.0 * kLength) * std::sin(theta_) +
                               3.0 / (kMass * kLength * kLength) * u) *
                                  kDt,
                 -kMaxSpeed, kMaxSpeed);
  theta_ += new_theta_dot * kDt;
  theta_dot_ = new_theta_dot;
  ++steps_;
  observe(result.observation);
  result.reward = -cost;
  result.terminated = false;
  result.truncated = steps_ >= max_episode_steps_;
}

void Pendulum::set_state(double theta, double theta_dot) {
  theta_ = theta;
  theta_dot_ = theta_dot;
}

void Pendulum::observe(std::vector<float>& observation) const {
  observation.resize(3);
  observation[0] = static_cast<float>(std::cos(theta_));
  observation[1] = static_cast<float>(std::sin(theta_));
  observation[2] = static_cast<float>(theta_dot_);
}

}  // namespace ppo
