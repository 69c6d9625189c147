#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jaco_model/manipulability.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::Data;
using jaco_model::Model;
using jaco_model::test_support::jaco;

TEST(JointLimitWeights, AreHalfAtALimitNearOneMidRangeAndFlooredOutside) {
  const Model& model = jaco();
  Eigen::VectorXd q = (model.lower_limits + model.upper_limits) / 2;
  EXPECT_GT(jaco_model::joint_limit_weights(model, q).minCoeff(), 0.999999);
  q = model.lower_limits;
  EXPECT_TRUE(jaco_model::joint_limit_weights(model, q).isApproxToConstant(0.5));
  q = model.upper_limits;
  EXPECT_TRUE(jaco_model::joint_limit_weights(model, q).isApproxToConstant(0.5));
  q = model.upper_limits.array() + 10.0;
  EXPECT_TRUE(jaco_model::joint_limit_weights(model, q).isApproxToConstant(0.001));
}

TEST(Manipulability, MatchesTheFormulaAndStaysWithinZeroAndOne) {
  const Model& model = jaco();
  Data data(model);
  const int frame = model.frame_id("j2s7s300_end_effector");
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = jaco_model::random_configuration(model, rng);
    const double index = jaco_model::manipulability(model, data, q, frame);
    const Eigen::MatrixXd jacobian = data.jacobian;
    const Eigen::VectorXd w = jaco_model::joint_limit_weights(model, q);
    Eigen::MatrixXd product = Eigen::MatrixXd::Zero(6, 6);
    for (int i = 0; i < model.nq; ++i)
      product += w[i] * jacobian.col(i) * jacobian.col(i).transpose();
    const double expected = std::pow(product.determinant(), 1.0 / 6.0) / (product.trace() / 6.0);
    EXPECT_NEAR(index, expected, 1e-9);
    EXPECT_GE(index, 0.0);
    EXPECT_LE(index, 1.0);  // geometric mean of eigenvalues over their arithmetic mean
  }
}

TEST(Manipulability, VanishesAtTheStretchedOutSingularity) {
  const Model& model = jaco();
  Data data(model);
  Eigen::VectorXd candle = Eigen::VectorXd::Zero(model.nq);
  candle.head<7>() << 0, M_PI, 0, M_PI, 0, M_PI, 0;
  const int frame = model.frame_id("j2s7s300_end_effector");
  EXPECT_LT(jaco_model::manipulability(model, data, candle, frame), 1e-6);
  Eigen::VectorXd bent = candle;
  bent.head<7>() << 0, 2.5, 0.3, 2.0, 0.2, 2.5, 0;
  EXPECT_GT(jaco_model::manipulability(model, data, bent, frame), 0.05);
}

}  // namespace
