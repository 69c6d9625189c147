#include <gtest/gtest.h>

#include "ppo/gae.hpp"

// Two sub-envs, three steps. Env 0 terminates at t = 1 and env 1 is truncated at t = 0, so both
// kinds of episode end share one batch.
TEST(Gae, MatchesHandComputationWithTerminationAndTruncationInOneBatch) {
  ppo::RolloutBuffer b(3, 2, 1, 1);
  // index t * 2 + e
  b.rewards = {1.0f, 2.0f, 0.5f, -1.0f, 2.0f, 0.0f};
  b.values = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  b.next_values = {0.3f, 9.0f, 7.0f, 0.6f, 1.5f, 2.5f};  // 9.0: V(final obs) of env 1's episode
  b.terminated = {0, 0, 1, 0, 0, 0};
  b.truncated = {0, 1, 0, 0, 0, 0};
  const double g = 0.9, l = 0.8;
  ppo::compute_gae(b, g, l);

  // env 0: t = 2 bootstraps from next_values (end of rollout); t = 1 terminates.
  const double d02 = 2.0 + g * 1.5 - 0.5;
  const double a02 = d02;
  const double d01 = 0.5 - 0.3;  // no bootstrap on termination; 7.0 is ignored
  const double a01 = d01;        // chain cut
  const double d00 = 1.0 + g * 0.3 - 0.1;
  const double a00 = d00 + g * l * a01;
  // env 1: t = 0 truncated: bootstrap with V(final obs) = 9 but cut the chain.
  const double d12 = 0.0 + g * 2.5 - 0.6;
  const double a12 = d12;
  const double d11 = -1.0 + g * 0.6 - 0.4;
  const double a11 = d11 + g * l * a12;
  const double d10 = 2.0 + g * 9.0 - 0.2;
  const double a10 = d10;

  const double expected[] = {a00, a10, a01, a11, a02, a12};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(b.advantages[i], expected[i], 1e-6) << "index " << i;
    EXPECT_NEAR(b.returns[i], expected[i] + b.values[i], 1e-6) << "index " << i;
  }
}

TEST(Gae, LambdaOneGivesDiscountedMonteCarloReturnsToTermination) {
  ppo::RolloutBuffer b(4, 1, 1, 1);
  b.rewards = {1.0f, 1.0f, 1.0f, 1.0f};
  b.values = {0.5f, -0.25f, 2.0f, 0.0f};
  b.next_values = {-0.25f, 2.0f, 0.0f, 100.0f};
  b.terminated = {0, 0, 0, 1};
  b.truncated = {0, 0, 0, 0};
  ppo::compute_gae(b, 0.5, 1.0);
  EXPECT_NEAR(b.returns[3], 1.0, 1e-6);
  EXPECT_NEAR(b.returns[2], 1.5, 1e-6);
  EXPECT_NEAR(b.returns[1], 1.75, 1e-6);
  EXPECT_NEAR(b.returns[0], 1.875, 1e-6);
}

TEST(Gae, LambdaZeroGivesOneStepTdErrors) {
  ppo::RolloutBuffer b(2, 1, 1, 1);
  b.rewards = {1.0f, 3.0f};
  b.values = {2.0f, 1.0f};
  b.next_values = {1.0f, 4.0f};
  b.terminated = {0, 0};
  b.truncated = {0, 0};
  ppo::compute_gae(b, 0.99, 0.0);
  EXPECT_NEAR(b.advantages[0], 1.0 + 0.99 * 1.0 - 2.0, 1e-6);
  EXPECT_NEAR(b.advantages[1], 3.0 + 0.99 * 4.0 - 1.0, 1e-6);
}
