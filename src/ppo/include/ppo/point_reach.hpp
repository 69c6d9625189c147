#pragma once
// A 2-D point that must reach a random goal: the package's second bundled task, small enough for
// a learning test of a few seconds, and one that ends on success and reports `success`.
#include "ppo/env.hpp"

namespace ppo {

/// Observation [px, py, gx - px, gy - py]; action: a velocity in [-1, 1]^2 applied for one step
/// of kStepSize; reward -|goal - position| per step; terminates with success (info "success" 1)
/// within kGoalRadius of the goal, truncates after max_episode_steps (success 0). Info "distance"
/// is the distance to the goal after the step.
class PointReach final : public Env {
 public:
  static constexpr double kArenaHalfWidth = 1.0;  // start and goal drawn in [-1, 1]^2
  static constexpr double kStepSize = 0.1;        // displacement per step at full action
  static constexpr double kGoalRadius = 0.1;

  explicit PointReach(std::size_t max_episode_steps = 50);

  const Box& observation_space() const override { return observation_space_; }
  const Box& action_space() const override { return action_space_; }
  void reset(std::uint64_t seed, std::vector<float>& observation) override;
  void step(const std::vector<float>& action, StepResult& result) override;

 private:
  void observe(std::vector<float>& observation) const;

  Box observation_space_;
  Box action_space_;
  std::size_t max_episode_steps_;
  std::size_t steps_ = 0;
  double position_[2] = {0.0, 0.0};  // written by reset() and step(), kept in the arena
  double goal_[2] = {0.0, 0.0};      // written by reset()
};

}  // namespace ppo
