#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <stdexcept>

#include "eval/bootstrap_interval.hpp"

namespace {

std::vector<double> normal_sample(int n, double mean, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(mean, 1.0);
  std::vector<double> values(n);
  for (double& v : values) v = normal(rng);
  return values;
}

TEST(BootstrapMeanInterval, IsReproducibleFromItsSeed) {
  const std::vector<double> values = normal_sample(40, 2.0, 1);
  eval::BootstrapRequest request;
  request.seed = 7;
  const eval::Interval a = eval::bootstrap_mean_interval(values, request);
  const eval::Interval b = eval::bootstrap_mean_interval(values, request);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  EXPECT_LT(a.lower, mean);
  EXPECT_GT(a.upper, mean);
}

TEST(BootstrapMeanInterval, HasRoughlyNominalCoverageAndNormalTheoryWidth) {
  // Property: over many samples of N(0, 1), n = 60, the 95 % interval covers 0 about 95 % of the
  // time (percentile bootstrap undercovers slightly at small n) and is about 2 * 1.96 / sqrt(n)
  // wide.
  eval::BootstrapRequest request;
  request.resamples = 500;
  int covered = 0;
  double width = 0.0;
  const int repetitions = 300;
  for (int r = 0; r < repetitions; ++r) {
    request.seed = r;
    const eval::Interval interval =
        eval::bootstrap_mean_interval(normal_sample(60, 0.0, 1000 + r), request);
    covered += interval.lower <= 0.0 && 0.0 <= interval.upper;
    width += interval.upper - interval.lower;
  }
  EXPECT_GT(covered, 0.89 * repetitions);
  EXPECT_LT(covered, 0.99 * repetitions);
  EXPECT_NEAR(width / repetitions, 2.0 * 1.96 / std::sqrt(60.0), 0.05);
}

TEST(BootstrapMeanInterval, CollapsesOnAConstantSample) {
  const eval::Interval interval = eval::bootstrap_mean_interval({3.5, 3.5, 3.5}, {});
  EXPECT_DOUBLE_EQ(interval.lower, 3.5);
  EXPECT_DOUBLE_EQ(interval.upper, 3.5);
}

TEST(BootstrapMeanInterval, RejectsBadRequests) {
  EXPECT_THAT([] { eval::bootstrap_mean_interval({}, {}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("empty")));
  eval::BootstrapRequest request;
  request.confidence = 1.5;
  EXPECT_THAT([&] { eval::bootstrap_mean_interval({1.0}, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("confidence")));
  request = {};
  request.resamples = 0;
  EXPECT_THAT([&] { eval::bootstrap_mean_interval({1.0}, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("resamples")));
}

}  // namespace
