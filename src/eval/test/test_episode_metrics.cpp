#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "eval/episode_metrics.hpp"
#include "toy_environment.hpp"

namespace {

// Always pushes by a fixed action.
class ConstantPolicy : public eval::Policy {
 public:
  explicit ConstantPolicy(double a) : a_(a) {}
  void reset(std::uint64_t) override {}
  Eigen::VectorXd act(const Eigen::VectorXd&) override { return Eigen::VectorXd::Constant(1, a_); }

 private:
  double a_;
};

double initial_x(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
}

TEST(RunEpisode, MatchesAHandComputedRollOut) {
  // Find a seed with x0 in (0.25, 0.35): pushing by -0.1 reaches |x| < 0.05 in exactly 3 steps.
  std::uint64_t seed = 0;
  while (!(initial_x(seed) > 0.25 && initial_x(seed) < 0.35)) ++seed;
  const double x0 = initial_x(seed);
  eval::test::ReachEnvironment environment;
  ConstantPolicy policy(-0.6);  // clipped to -0.1 by the env; force 12 N > 10 N every step
  const eval::EpisodeMetrics m = eval::run_episode(environment, policy, seed, {});
  EXPECT_EQ(m.seed, seed);
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.length, 3);
  EXPECT_EQ(m.steps_to_success, 3);
  EXPECT_NEAR(m.episode_return, -(std::abs(x0 - 0.1) + std::abs(x0 - 0.2) + std::abs(x0 - 0.3)),
              1e-12);
  EXPECT_DOUBLE_EQ(m.max_force_on_human, 12.0);
  EXPECT_DOUBLE_EQ(m.mean_force_on_human, 12.0);
  EXPECT_EQ(m.steps_force_above_limit, 3);
  EXPECT_EQ(m.task_counters.at("overshoots"), x0 - 0.3 < 0 ? 1.0 : 0.0);
}

TEST(RunEpisode, StopsAtTheTimeLimitOrTheRequestedCap) {
  eval::test::ReachEnvironment environment;
  ConstantPolicy away(0.0);
  std::uint64_t seed = 0;
  while (std::abs(initial_x(seed)) < 0.5) ++seed;
  eval::EpisodeMetrics m = eval::run_episode(environment, away, seed, {});
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.length, eval::test::ReachEnvironment::kTimeLimit);
  EXPECT_EQ(m.steps_to_success, -1);
  eval::EpisodeRequest request;
  request.max_steps = 7;
  m = eval::run_episode(environment, away, seed, request);
  EXPECT_EQ(m.length, 7);
  request.max_steps = 0;
  EXPECT_THAT([&] { eval::run_episode(environment, away, seed, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("max_steps")));
}

}  // namespace
