#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/generator.hpp"

TEST(Generator, SameSeedGivesSameStreamAndOtherSeedsDiffer) {
  nn_core::Generator a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Generator, UniformAndNormalHaveTheRightMoments) {
  nn_core::Generator g(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const float u = g.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    su += u;
    const double z = g.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.015);
}

TEST(Generator, BelowStaysInRangeAndRejectsZero) {
  nn_core::Generator g(3);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(g.below(7), 7u);
  EXPECT_THROW(g.below(0), std::invalid_argument);
}
