#include <gtest/gtest.h>

#include <cmath>
#include <nn_core/generator.hpp>
#include <vector>

#include "ppo/observation_normalizer.hpp"
#include "ppo/reward_scaler.hpp"
#include "ppo/running_mean_std.hpp"

TEST(RunningMeanStd, BatchMergesEqualStatisticsOfAllDataAtOnce) {
  nn_core::Generator random(11);
  std::vector<float> data(3 * 100);
  for (auto& x : data) x = static_cast<float>(random.normal() * 3.0 + 1.5);
  ppo::RunningMeanStd in_parts(3), at_once(3);
  in_parts.update(data.data(), 10);
  in_parts.update(data.data() + 30, 57);
  in_parts.update(data.data() + 30 + 3 * 57, 33);
  at_once.update(data.data(), 100);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(in_parts.mean()[i], at_once.mean()[i], 1e-9);
    EXPECT_NEAR(in_parts.var()[i], at_once.var()[i], 1e-9);
  }
  EXPECT_NEAR(in_parts.count(), 100.0 + 1e-4, 1e-9);
}

TEST(RunningMeanStd, MatchesHandComputationWithPriorCount) {
  // Prior mean 0, var 1, count 1e-4, then the batch {1, 3}: batch mean 2, batch var 1.
  ppo::RunningMeanStd stats(1);
  const float batch[] = {1.0f, 3.0f};
  stats.update(batch, 2);
  const double n = 1e-4, total = n + 2.0;
  const double mean = 2.0 * 2.0 / total;
  const double var = (1.0 * n + 2.0 * 1.0 + 4.0 * n * 2.0 / total) / total;
  EXPECT_NEAR(stats.mean()[0], mean, 1e-12);
  EXPECT_NEAR(stats.var()[0], var, 1e-12);
}

TEST(ObservationNormalizer, NormalisesWithRunningStatsAndClips) {
  ppo::ObservationNormalizer normalizer(2, true, 1.5);
  const float batch[] = {1.0f, 10.0f, 3.0f, 30.0f};
  normalizer.update(batch, 2);
  const float probe[] = {2.0f, 100.0f};
  float out[2];
  normalizer.normalize(probe, 1, out);
  const auto& s = normalizer.stats();
  EXPECT_NEAR(out[0], (2.0 - s.mean()[0]) / std::sqrt(s.var()[0] + 1e-8), 1e-5);
  EXPECT_FLOAT_EQ(out[1], 1.5);
}

TEST(ObservationNormalizer, DisabledPassesThrough) {
  ppo::ObservationNormalizer normalizer(2, false);
  const float batch[] = {100.0f, -20.0f};
  normalizer.update(batch, 1);
  float out[2];
  normalizer.normalize(batch, 1, out);
  EXPECT_EQ(out[0], 100.0f);
  EXPECT_EQ(out[1], -20.0f);
  EXPECT_EQ(normalizer.stats().count(), ppo::RunningMeanStd::kInitialCount);
}

TEST(RewardScaler, DividesByReturnStdAndResetsReturnAtEpisodeEnd) {
  ppo::RewardScaler scaler(2, true, 0.5, 10.0);
  std::vector<float> out;
  scaler.scale({1.0, 2.0}, {0, 1}, out);
  // G = {1, 2}; stats of {1, 2} over prior (0, 1, 1e-4).
  ppo::RunningMeanStd reference(1);
  const double g1[] = {1.0, 2.0};
  reference.update(g1, 2);
  double inv_std = 1.0 / std::sqrt(reference.var()[0] + 1e-8);
  EXPECT_NEAR(out[0], 1.0 * inv_std, 1e-6);
  EXPECT_NEAR(out[1], 2.0 * inv_std, 1e-6);
  EXPECT_EQ(scaler.returns()[0], 1.0);
  EXPECT_EQ(scaler.returns()[1], 0.0);  // env 1 ended
  scaler.scale({4.0, 4.0}, {0, 0}, out);
  const double g2[] = {0.5 * 1.0 + 4.0, 4.0};
  reference.update(g2, 2);
  inv_std = 1.0 / std::sqrt(reference.var()[0] + 1e-8);
  EXPECT_NEAR(out[0], 4.0 * inv_std, 1e-6);
  EXPECT_NEAR(scaler.returns()[0], 4.5, 1e-12);
}

TEST(RewardScaler, ClipsScaledRewards) {
  ppo::RewardScaler scaler(1, true, 0.99, 2.0);
  std::vector<float> out;
  scaler.scale({0.001}, {0}, out);
  scaler.scale({1000.0}, {0}, out);
  EXPECT_FLOAT_EQ(out[0], 2.0f);
  EXPECT_THROW(scaler.scale({1.0, 2.0}, {0, 0}, out), std::invalid_argument);
}
