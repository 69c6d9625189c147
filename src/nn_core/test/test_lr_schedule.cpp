#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/nn_core.hpp"

TEST(LRSchedule, ConstantAndLinearDecayFollowCleanRl) {
  EXPECT_DOUBLE_EQ(nn_core::ConstantSchedule().factor(123), 1.0);
  const nn_core::LinearDecaySchedule linear(100);
  EXPECT_DOUBLE_EQ(linear.factor(0), 1.0);
  EXPECT_DOUBLE_EQ(linear.factor(25), 0.75);
  EXPECT_NEAR(linear.factor(99), 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(linear.factor(150), 0.0);
  EXPECT_DOUBLE_EQ(nn_core::LinearDecaySchedule(10, 0.1).factor(10), 0.1);
  EXPECT_THROW(nn_core::LinearDecaySchedule(0), std::invalid_argument);
}

TEST(LRSchedule, CosineWithWarmupMatchesDiffusers) {
  const nn_core::CosineWarmupSchedule cosine(10, 110);
  EXPECT_DOUBLE_EQ(cosine.factor(0), 0.0);
  EXPECT_DOUBLE_EQ(cosine.factor(5), 0.5);
  EXPECT_DOUBLE_EQ(cosine.factor(10), 1.0);
  EXPECT_NEAR(cosine.factor(60), 0.5, 1e-12);
  EXPECT_NEAR(cosine.factor(35), 0.5 * (1 + std::cos(M_PI * 0.25)), 1e-12);
  EXPECT_NEAR(cosine.factor(110), 0.0, 1e-12);
  EXPECT_THROW(nn_core::CosineWarmupSchedule(20, 10), std::invalid_argument);
}

TEST(LRSchedule, ApplyScalesEachGroupsInitialRate) {
  nn_core::Tensor a = nn_core::Tensor::zeros({1}).set_requires_grad(true);
  nn_core::Tensor b = nn_core::Tensor::zeros({1}).set_requires_grad(true);
  nn_core::Adam adam({nn_core::ParamGroup{{a}, 1.0, {}}, nn_core::ParamGroup{{b}, 0.1, {}}}, {});
  nn_core::LinearDecaySchedule(4).apply(adam, 1);
  EXPECT_DOUBLE_EQ(adam.lr(0), 0.75);
  EXPECT_DOUBLE_EQ(adam.lr(1), 0.075);
}
