#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/mcnemar_test.hpp"

namespace {

TEST(McNemarExact, MatchesHandComputedBinomialTails) {
  // b = 10, c = 2: 2 (C(12,0) + C(12,1) + C(12,2)) / 2^12 = 158 / 4096.
  EXPECT_NEAR(eval::mcnemar_exact(10, 2).p_value, 158.0 / 4096.0, 1e-12);
  // b = 5, c = 15: 2 * 21700 / 2^20 (statsmodels mcnemar(exact=True) gives 0.0413895).
  EXPECT_NEAR(eval::mcnemar_exact(5, 15).p_value, 0.04138946533203125, 1e-12);
}

TEST(McNemarExact, IsOneWithoutDiscordantPairsOrWithBalancedOnes) {
  EXPECT_EQ(eval::mcnemar_exact(0, 0).p_value, 1.0);
  EXPECT_NEAR(eval::mcnemar_exact(4, 3).p_value, 1.0, 1e-12);
}

TEST(McNemarExact, IsSymmetricAndStaysFiniteForLargeCounts) {
  EXPECT_DOUBLE_EQ(eval::mcnemar_exact(3, 17).p_value, eval::mcnemar_exact(17, 3).p_value);
  const double p = eval::mcnemar_exact(400, 600).p_value;
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1e-9);
  EXPECT_NEAR(eval::mcnemar_exact(500, 500).p_value, 1.0, 1e-9);
}

TEST(McNemarExact, CountsDiscordantPairsOfPairedOutcomes) {
  const std::vector<bool> ppo = {true, false, false, true, false, false};
  const std::vector<bool> diffusion = {true, true, true, false, true, false};
  const eval::McNemarResult result = eval::mcnemar_exact(ppo, diffusion);
  EXPECT_EQ(result.only_first, 1);
  EXPECT_EQ(result.only_second, 3);
  EXPECT_NEAR(result.p_value, 2.0 * (1 + 4) / 16.0, 1e-12);
}

TEST(McNemarExact, RejectsUnpairedOutcomes) {
  EXPECT_THAT(
      [] {
        eval::mcnemar_exact(std::vector<bool>{true}, std::vector<bool>{true, false});
      },
      testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("sizes 1 and 2")));
  EXPECT_THAT([] { eval::mcnemar_exact(-1, 2); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("-1")));
}

}  // namespace
