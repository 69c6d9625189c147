#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jaco_model/random_configuration.hpp"
#include "test_support.hpp"

namespace {

TEST(RandomConfiguration, StaysWithinLimitsAndOneTurnForContinuousJoints) {
  const jaco_model::Model& model = jaco_model::test_support::jaco();
  std::mt19937_64 rng(3);
  Eigen::VectorXd lowest = Eigen::VectorXd::Constant(model.nq, INFINITY);
  Eigen::VectorXd highest = Eigen::VectorXd::Constant(model.nq, -INFINITY);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::VectorXd q = jaco_model::random_configuration(model, rng);
    lowest = lowest.cwiseMin(q);
    highest = highest.cwiseMax(q);
  }
  for (int i = 0; i < model.nq; ++i) {
    const bool continuous =
        model.joints[model.q_joints[i]].type == jaco_model::JointType::kContinuous;
    const double lower = continuous ? -M_PI : model.lower_limits[i];
    const double upper = continuous ? M_PI : model.upper_limits[i];
    EXPECT_GE(lowest[i], lower) << i;
    EXPECT_LE(highest[i], upper) << i;
    // 2000 draws cover all but a few percent of each range.
    EXPECT_LT(lowest[i] - lower, 0.02 * (upper - lower)) << i;
    EXPECT_LT(upper - highest[i], 0.02 * (upper - lower)) << i;
  }
}

TEST(RandomConfiguration, SameSeedGivesTheSameConfiguration) {
  const jaco_model::Model& model = jaco_model::test_support::jaco();
  std::mt19937_64 first(11), second(11);
  EXPECT_EQ(jaco_model::random_configuration(model, first),
            jaco_model::random_configuration(model, second));
}

}  // namespace
