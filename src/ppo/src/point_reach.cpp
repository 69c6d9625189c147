#include "ppo/point_reach.hpp"

#include <algorithm>
#include <cmath>
#include <nn_core/generator.hpp>

namespace ppo {

PointReach::PointReach(std::size_t max_episode_steps)
    : observation_space_{{-1.0f, -1.0f, -2.0f, -2.0f}, {1.0f, 1.0f, 2.0f, 2.0f}},
      action_space_{{-1.0f, -1.0f}, {1.0f, 1.0f}},
      max_episode_steps_(max_episode_steps) {}

void PointReach::reset(std::uint64_t seed, std::vector<float>& observation) {
  nn_core::Generator generator(seed);
  const auto draw = [&] { return kArenaHalfWidth * (2.0 * generator.uniform_double() - 1.0); };
  for (double& p : position_) p = draw();
  for (double& g : goal_) g = draw();
  steps_ = 0;
  observe(observation);
}

void PointReach::step(const std::vector<float>& action, StepResult& result) {
  for (int i = 0; i < 2; ++i) {
    const double velocity = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
    position_[i] =
        std::clamp(position_[i] + kStepSize * velocity, -kArenaHalfWidth, kArenaHalfWidth);
  }
  ++steps_;
  const double distance = std::hypot(goal_[0] - position_[0], goal_[1] - position_[1]);
  const bool success = distance < kGoalRadius;
  observe(result.observation);
  result.reward = -distance;
  result.terminated = success;
  result.truncated = !success && steps_ >= max_episode_steps_;
  result.info.set("success", success ? 1.0 : 0.0);
  result.info.set("distance", distance);
}

void PointReach::observe(std::vector<float>& observation) const {
  observation.resize(4);
  observation[0] = static_cast<float>(position_[0]);
  observation[1] = static_cast<float>(position_[1]);
  observation[2] = static_cast<float>(goal_[0] - position_[0]);
  observation[3] = static_cast<float>(goal_[1] - position_[1]);
}

}  // namespace ppo
