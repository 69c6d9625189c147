#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/wilson_interval.hpp"

namespace {

// Newcombe (1998), "Two-sided confidence intervals for the single proportion", Table I, method 3.
struct Published {
  int successes, trials;
  double lower, upper;
};

TEST(WilsonInterval, MatchesNewcombesPublishedIntervals) {
  for (const Published& row : {Published{81, 263, 0.2553, 0.3662},
                               Published{15, 148, 0.0624, 0.1605}, Published{0, 20, 0.0, 0.1611},
                               Published{1, 29, 0.0061, 0.1718}, Published{29, 29, 0.8830, 1.0}}) {
    const eval::Interval interval = eval::wilson_interval(row.successes, row.trials);
    EXPECT_NEAR(interval.lower, row.lower, 5e-5) << row.successes << "/" << row.trials;
    EXPECT_NEAR(interval.upper, row.upper, 5e-5) << row.successes << "/" << row.trials;
  }
}

TEST(WilsonInterval, ContainsTheObservedProportionAndNarrowsWithMoreTrials) {
  for (int trials : {5, 50, 500}) {
    for (int successes = 0; successes <= trials; successes += trials / 5) {
      const eval::Interval interval = eval::wilson_interval(successes, trials);
      const double p = static_cast<double>(successes) / trials;
      EXPECT_LE(interval.lower, p);
      EXPECT_GE(interval.upper, p);
      EXPECT_GE(interval.lower, 0.0);
      EXPECT_LE(interval.upper, 1.0);
    }
  }
  const eval::Interval small = eval::wilson_interval(5, 10);
  const eval::Interval large = eval::wilson_interval(500, 1000);
  EXPECT_LT(large.upper - large.lower, small.upper - small.lower);
}

TEST(WilsonInterval, RejectsImpossibleCounts) {
  EXPECT_THAT([] { eval::wilson_interval(3, 0); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("trials")));
  EXPECT_THAT([] { eval::wilson_interval(11, 10); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("got 11")));
  EXPECT_THAT([] { eval::wilson_interval(-1, 10); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("successes")));
}

}  // namespace
