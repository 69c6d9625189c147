#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ppo/random.hpp"

TEST(Random, SameSeedGivesSameSequenceAndStateRestoresIt) {
  ppo::Random a(42), b(42);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  const ppo::Random::State saved = a.state();
  const double x = a.normal();
  const double y = a.uniform();
  b.set_state(saved);
  EXPECT_EQ(b.normal(), x);
  EXPECT_EQ(b.uniform(), y);
}

TEST(Random, NormalHasZeroMeanAndUnitVariance) {
  ppo::Random random(7);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = random.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.01);
}

TEST(Random, UniformAndBelowStayInRange) {
  ppo::Random random(3);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const double u = random.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    ++counts[random.below(5)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_THROW(random.below(0), std::invalid_argument);
}

TEST(Random, MixSeedSeparatesStreams) {
  EXPECT_NE(ppo::mix_seed(1, 0), ppo::mix_seed(1, 1));
  EXPECT_NE(ppo::mix_seed(1, 0), ppo::mix_seed(2, 0));
  EXPECT_EQ(ppo::mix_seed(5, 9), ppo::mix_seed(5, 9));
}
