#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/random.hpp"

namespace ddpm_policy {
namespace {

double cosine_g(double u) {
  const double c = std::cos((u + 0.008) / 1.008 * std::acos(-1.0) / 2.0);
  return c * c;
}

TEST(NoiseSchedule, CosineMatchesReferenceValues) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  ASSERT_EQ(schedule.num_timesteps(), 100);
  const double betas_head[] = {6.31282e-4, 1.11694e-3, 1.60290e-3, 2.08940e-3, 2.57669e-3};
  const double betas_tail[] = {0.359533, 0.437181, 0.555376, 0.749939, 0.999};
  const double abar_head[] = {0.999369, 0.998252, 0.996652, 0.994570, 0.992007};
  const double abar_tail[] = {3.88100e-3, 2.18430e-3, 9.71193e-4, 2.42857e-4, 2.42857e-7};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(schedule.beta(i), betas_head[i], 1e-5 * betas_head[i]) << i;
    EXPECT_NEAR(schedule.beta(95 + i), betas_tail[i], 1e-5 * betas_tail[i]) << i;
    EXPECT_NEAR(schedule.alpha_bar(i), abar_head[i], 1e-5 * abar_head[i]) << i;
    EXPECT_NEAR(schedule.alpha_bar(95 + i), abar_tail[i], 1e-5 * abar_tail[i]) << i;
  }
  EXPECT_NEAR(schedule.alpha_bar(49), 0.493844, 1e-6);
  EXPECT_NEAR(schedule.posterior_variance(1), 4.03489e-4, 1e-9);
  EXPECT_NEAR(schedule.posterior_variance(2), 8.36742e-4, 1e-9);
  EXPECT_NEAR(schedule.posterior_variance(3), 1.28812e-3, 1e-8);
  EXPECT_NEAR(schedule.posterior_variance(99), 0.998758, 1e-6);
}

TEST(NoiseSchedule, CosineAlphaBarIsTheClosedFormRatioBelowTheCap) {
  for (const int steps : {10, 100, 1000}) {
    const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(steps);
    for (int i = 0; i + 1 < steps; ++i) {
      const double closed_form = cosine_g(static_cast<double>(i + 1) / steps) / cosine_g(0.0);
      EXPECT_NEAR(schedule.alpha_bar(i), closed_form, 1e-12) << "steps " << steps << " i " << i;
    }
    EXPECT_DOUBLE_EQ(schedule.beta(steps - 1), 0.999);
  }
}

TEST(NoiseSchedule, LinearBetasAndItsShortfallAtHundredSteps) {
  const NoiseSchedule schedule = NoiseSchedule::linear(100, 1e-4, 0.02);
  EXPECT_DOUBLE_EQ(schedule.beta(0), 1e-4);
  EXPECT_DOUBLE_EQ(schedule.beta(99), 0.02);
  EXPECT_NEAR(schedule.beta(50) - schedule.beta(49), (0.02 - 1e-4) / 99, 1e-15);
  double product = 1.0;
  for (int i = 0; i < 100; ++i) product *= 1.0 - (1e-4 + (0.02 - 1e-4) * i / 99);
  EXPECT_NEAR(schedule.alpha_bar(99), product, 1e-12);
  EXPECT_NEAR(schedule.alpha_bar(99), 0.364, 1e-3);  // far from pure noise
  EXPECT_NEAR(NoiseSchedule::linear(1000, 1e-4, 0.02).alpha_bar(999), 4.04e-5, 1e-7);
}

TEST(NoiseSchedule, PosteriorVarianceFollowsDdpmFormula) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(50);
  EXPECT_DOUBLE_EQ(schedule.posterior_variance(0), 1e-20);
  for (int t = 1; t < 50; ++t) {
    const double expected =
        (1.0 - schedule.alpha_bar(t - 1)) / (1.0 - schedule.alpha_bar(t)) * schedule.beta(t);
    EXPECT_DOUBLE_EQ(schedule.posterior_variance(t), expected);
    EXPECT_LT(schedule.posterior_variance(t), schedule.beta(t));
  }
}

TEST(NoiseSchedule, ForwardNoisingHasTheMarginalMeanAndVariance) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  Rng rng(7);
  constexpr int kSamples = 20000;
  for (const int t : {0, 30, 70, 99}) {
    RowMatrix x0 = RowMatrix::Constant(kSamples, 2, 0.0f);
    x0.col(0).setConstant(0.8f);
    x0.col(1).setConstant(-0.5f);
    const RowMatrix noise = standard_normal(kSamples, 2, rng);
    const RowMatrix noisy = schedule.add_noise(x0, noise, std::vector<int>(kSamples, t));
    for (int j = 0; j < 2; ++j) {
      const double mean = noisy.col(j).cast<double>().mean();
      const double variance = (noisy.col(j).cast<double>().array() - mean).square().mean();
      const double expected_mean = std::sqrt(schedule.alpha_bar(t)) * x0(0, j);
      EXPECT_NEAR(mean, expected_mean, 4.0 * std::sqrt((1.0 - schedule.alpha_bar(t)) / kSamples))
          << "t " << t;
      EXPECT_NEAR(variance, 1.0 - schedule.alpha_bar(t), 0.05 * (1.0 - schedule.alpha_bar(t)))
          << "t " << t;
    }
  }
}

TEST(NoiseSchedule, AddNoiseUsesEachSamplesOwnTimestep) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  const RowMatrix x0 = RowMatrix::Ones(4, 3);
  const RowMatrix noise = RowMatrix::Zero(4, 3);
  const RowMatrix noisy = schedule.add_noise(x0, noise, {0, 99});
  EXPECT_FLOAT_EQ(noisy(1, 2), static_cast<float>(std::sqrt(schedule.alpha_bar(0))));
  EXPECT_FLOAT_EQ(noisy(2, 0), static_cast<float>(std::sqrt(schedule.alpha_bar(99))));
}

TEST(NoiseSchedule, RejectsBadArguments) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  EXPECT_THAT([] { NoiseSchedule::squaredcos_cap_v2(1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("num_timesteps must be >= 2")));
  EXPECT_THROW(NoiseSchedule::linear(10, 0.02, 1e-4), std::invalid_argument);
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(10);
  EXPECT_THAT(
      [&] {
        schedule.add_noise(RowMatrix::Zero(4, 2), RowMatrix::Zero(4, 2), {0, 10});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("timestep 10 outside [0, 10)")));
  EXPECT_THROW(schedule.add_noise(RowMatrix::Zero(3, 2), RowMatrix::Zero(3, 2), {0, 1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace ddpm_policy
