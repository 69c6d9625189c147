#include <gtest/gtest.h>

#include <cmath>

#include "ppo/point_reach.hpp"

TEST(PointReach, MovingStraightToTheGoalSucceedsAndTerminates) {
  ppo::PointReach env;
  std::vector<float> obs;
  env.reset(5, obs);
  ppo::StepResult result;
  for (int t = 0; t < 50; ++t) {
    const double dx = obs[2], dy = obs[3];
    const double norm = std::max(std::hypot(dx, dy), 1e-9);
    const double scale = std::min(1.0, norm / ppo::PointReach::kStepSize) / norm;
    env.step({static_cast<float>(dx * scale), static_cast<float>(dy * scale)}, result);
    obs = result.observation;
    EXPECT_LE(result.reward, 0.0);
    if (result.terminated) break;
  }
  EXPECT_TRUE(result.terminated);
  EXPECT_FALSE(result.truncated);
  EXPECT_EQ(result.info.get("success").value(), 1.0);
}

TEST(PointReach, StandingStillTruncatesWithoutSuccess) {
  ppo::PointReach env(10);
  std::vector<float> obs;
  env.reset(6, obs);
  if (std::hypot(obs[2], obs[3]) < ppo::PointReach::kGoalRadius) GTEST_SKIP();
  ppo::StepResult result;
  for (int t = 1; t <= 10; ++t) {
    result.info.clear();
    env.step({0.0f, 0.0f}, result);
    ASSERT_EQ(result.truncated, t == 10);
  }
  EXPECT_FALSE(result.terminated);
  EXPECT_EQ(result.info.get("success").value(), 0.0);
  EXPECT_NEAR(result.reward, -std::hypot(obs[2], obs[3]), 1e-6);
  EXPECT_NEAR(result.info.get("distance").value(), std::hypot(obs[2], obs[3]), 1e-6);
}
