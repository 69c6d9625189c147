#include <gtest/gtest.h>

#include <cmath>

#include "ppo/pendulum.hpp"

TEST(Pendulum, AngleNormalizeFollowsPythonModulo) {
  EXPECT_NEAR(ppo::angle_normalize(0.5), 0.5, 1e-12);
  EXPECT_NEAR(ppo::angle_normalize(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(ppo::angle_normalize(-3.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(ppo::angle_normalize(M_PI), -M_PI, 1e-12);
}

TEST(Pendulum, StepMatchesGymnasiumDynamicsByHand) {
  ppo::Pendulum env;
  std::vector<float> obs;
  env.reset(1, obs);
  env.set_state(2.5, -0.7);
  ppo::StepResult result;
  env.step({3.0f}, result);  // torque clipped to 2
  const double u = 2.0;
  const double th = 2.5, thdot = -0.7;
  const double cost = th * th + 0.1 * thdot * thdot + 0.001 * u * u;
  const double new_thdot = thdot + (3.0 * 10.0 / 2.0 * std::sin(th) + 3.0 * u) * 0.05;
  const double new_th = th + new_thdot * 0.05;
  EXPECT_DOUBLE_EQ(result.reward, -cost);
  EXPECT_DOUBLE_EQ(env.theta_dot(), new_thdot);
  EXPECT_DOUBLE_EQ(env.theta(), new_th);
  EXPECT_FLOAT_EQ(result.observation[0], static_cast<float>(std::cos(new_th)));
  EXPECT_FLOAT_EQ(result.observation[1], static_cast<float>(std::sin(new_th)));
  EXPECT_FLOAT_EQ(result.observation[2], static_cast<float>(new_thdot));
  EXPECT_FALSE(result.terminated);
  EXPECT_FALSE(result.truncated);
}

TEST(Pendulum, CostUsesTheNormalisedAngleAndSpeedIsClipped) {
  ppo::Pendulum env;
  std::vector<float> obs;
  env.reset(1, obs);
  env.set_state(2.0 * M_PI + 0.1, 7.9);
  ppo::StepResult result;
  env.step({2.0f}, result);
  EXPECT_NEAR(result.reward, -(0.01 + 0.1 * 7.9 * 7.9 + 0.004), 1e-9);
  EXPECT_DOUBLE_EQ(env.theta_dot(), 8.0);
}

TEST(Pendulum, ResetDrawsFromTheGymnasiumRangesAndTruncatesAt200) {
  ppo::Pendulum env;
  std::vector<float> obs;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    env.reset(seed, obs);
    ASSERT_GE(env.theta(), -M_PI);
    ASSERT_LE(env.theta(), M_PI);
    ASSERT_GE(env.theta_dot(), -1.0);
    ASSERT_LE(env.theta_dot(), 1.0);
  }
  ppo::StepResult result;
  for (int t = 1; t <= 200; ++t) {
    env.step({0.0f}, result);
    ASSERT_EQ(result.truncated, t == 200) << "step " << t;
  }
}

TEST(Pendulum, SameSeedSameEpisode) {
  ppo::Pendulum a, b;
  std::vector<float> oa, ob;
  a.reset(99, oa);
  b.reset(99, ob);
  EXPECT_EQ(oa, ob);
  a.reset(100, ob);
  EXPECT_NE(oa, ob);
}
