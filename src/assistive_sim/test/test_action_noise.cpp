#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "assistive_sim/action_noise.hpp"

namespace assistive_sim {
namespace {

TEST(ActionNoise, DrawsIndependentNormalsOfTheGivenSpread) {
  ActionNoise noise(0.3, 7);
  const int draws = 20000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(2), square = Eigen::VectorXd::Zero(2);
  double cross = 0.0;
  for (int i = 0; i < draws; ++i) {
    Eigen::VectorXd action = Eigen::VectorXd::Constant(2, 0.5);
    noise.perturb(action);
    const Eigen::VectorXd d = action.array() - 0.5;
    sum += d;
    square += d.cwiseProduct(d);
    cross += d[0] * d[1];
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(sum[k] / draws, 0.0, 0.01);  // 4.7 standard errors of the mean
    EXPECT_NEAR(std::sqrt(square[k] / draws), 0.3, 0.006);
  }
  EXPECT_NEAR(cross / draws / (0.3 * 0.3), 0.0, 0.03);
}

TEST(ActionNoise, SameSeedSameNoiseAndZeroSigmaChangesNothing) {
  ActionNoise a(0.5, 11), b(0.5, 11), c(0.5, 12), none(0.0, 11);
  const Eigen::VectorXd original = Eigen::VectorXd::LinSpaced(7, -1.0, 1.0);
  Eigen::VectorXd x = original, y = original, z = original, w = original;
  a.perturb(x);
  b.perturb(y);
  c.perturb(z);
  none.perturb(w);
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
  EXPECT_EQ(w, original);
}

TEST(ActionNoise, RejectsANegativeOrNonFiniteSigma) {
  for (const double sigma :
       {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THAT([&] { ActionNoise(sigma, 1); },
                testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("sigma")));
  }
}

}  // namespace
}  // namespace assistive_sim
