#include <gtest/gtest.h>

#include "human_model/body.hpp"
#include "human_model/joint_limits.hpp"

using human_model::BodyParams;

TEST(JointLimits, LimitScaleShrinksExactlyJoints0To23) {
  const auto body = human_model::build_body(BodyParams{});
  const auto nominal = human_model::nominal_limits(body);
  const auto scaled = human_model::scaled_limits(body, 0.6);
  for (int j = 0; j < human_model::kNumJoints; ++j) {
    const double factor = j < 24 ? 0.6 : 1.0;
    EXPECT_DOUBLE_EQ(scaled.lower[j], factor * nominal.lower[j]) << j;
    EXPECT_DOUBLE_EQ(scaled.upper[j], factor * nominal.upper[j]) << j;
    if (j < 24) {
      EXPECT_LT(scaled.upper[j] - scaled.lower[j], nominal.upper[j] - nominal.lower[j]);
    }
  }
  EXPECT_EQ(nominal.lower[human_model::joint::kStomachFixed], 0.0);
  EXPECT_EQ(nominal.upper[human_model::joint::kStomachFixed], 0.0);
}

TEST(JointLimits, ScaleOutsideZeroToOneIsRejected) {
  const auto body = human_model::build_body(BodyParams{});
  EXPECT_THROW(human_model::scaled_limits(body, 0.0), std::invalid_argument);
  EXPECT_THROW(human_model::scaled_limits(body, 1.5), std::invalid_argument);
  EXPECT_NO_THROW(human_model::scaled_limits(body, 1.0));
}

TEST(JointLimits, ClampKeepsInsideValuesAndMovesOthersToTheBound) {
  const auto body = human_model::build_body(BodyParams{});
  const auto limits = human_model::nominal_limits(body);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(human_model::kNumJoints, 10.0);
  EXPECT_EQ(human_model::clamp_to_limits(limits, q), limits.upper);
  q.setConstant(-10.0);
  EXPECT_EQ(human_model::clamp_to_limits(limits, q), limits.lower);
  const Eigen::VectorXd middle = (limits.lower + limits.upper) / 2;
  EXPECT_EQ(human_model::clamp_to_limits(limits, middle), middle);
  EXPECT_THROW(human_model::clamp_to_limits(limits, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}
