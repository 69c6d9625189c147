#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nn_core/generator.hpp"

TEST(Generator, SameSeedGivesSameStreamAndOtherSeedsDiffer) {
  nn_core::Generator a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Generator, FillUniformDrawsWhatSuccessiveUniformCallsDraw) {
  nn_core::Generator one_by_one(7), filled(7);
  std::vector<float> values(1001);
  filled.fill_uniform(values.data(), static_cast<int64_t>(values.size()));
  for (const float value : values) EXPECT_EQ(value, one_by_one.uniform());
  EXPECT_EQ(filled.next_u64(), one_by_one.next_u64());  // the stream continues in step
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

TEST(Generator, SavedStateContinuesTheStreamExactly) {
  nn_core::Generator a(5);
  a.next_u64();
  a.normal();  // leaves the second Box-Muller draw cached
  const std::string saved = a.state();
  nn_core::Generator b(99);
  b.set_state(saved);
  EXPECT_EQ(b.state(), saved);
  EXPECT_EQ(a.normal(), b.normal());  // the cached draw
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(a.next_u64(), b.next_u64());
    EXPECT_EQ(a.normal(), b.normal());
  }
  nn_core::Generator fresh(7), copy(0);
  copy.set_state(fresh.state());
  EXPECT_EQ(fresh.uniform(), copy.uniform());
}

TEST(Generator, MalformedStatesAreRejectedAndChangeNothing) {
  nn_core::Generator g(3);
  const std::string before = g.state();
  for (const std::string& bad :
       {std::string(""), std::string("xoshiro256** 1 2 3"), std::string("pcg 1 2 3 4 -"),
        std::string("xoshiro256** 0 0 0 0 -"), std::string("xoshiro256** 1 2 3 4 -  extra"),
        std::string("xoshiro256** 1 2 3 4 3f80"), std::string("xoshiro256** 1 2 3 4 zz")}) {
    EXPECT_THROW(g.set_state(bad), std::invalid_argument) << bad;
    EXPECT_EQ(g.state(), before);
  }
}
