#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/nn_core.hpp"

using nn_core::Tensor;

TEST(EMAModel, DecayFollowsDiffusionPolicysPowerLaw) {
  nn_core::Generator g(1);
  nn_core::Linear model(2, 2, g);
  const nn_core::EMAModel ema(model, {0, 1.0, 0.75, 0.0, 0.9999});
  EXPECT_DOUBLE_EQ(ema.decay_at(0), 0.0);
  EXPECT_DOUBLE_EQ(ema.decay_at(1), 0.0);
  EXPECT_NEAR(ema.decay_at(2), 1.0 - std::pow(2.0, -0.75), 1e-12);
  EXPECT_NEAR(ema.decay_at(101), 1.0 - std::pow(101.0, -0.75), 1e-12);
  EXPECT_DOUBLE_EQ(ema.decay_at(100000000), 0.9999);
  const nn_core::EMAModel delayed(model, {10, 1.0, 0.75, 0.0, 0.9999});
  EXPECT_DOUBLE_EQ(delayed.decay_at(11), 0.0);
  EXPECT_NEAR(delayed.decay_at(12), 1.0 - std::pow(2.0, -0.75), 1e-12);
}

TEST(EMAModel, AveragesParametersWithTheScheduledDecay) {
  nn_core::Generator g(2);
  nn_core::Linear model(1, 1, g);
  model.weight.data()[0] = 1.0f;
  nn_core::EMAModel ema(model);
  ema.step(model);  // decay 0: copy
  EXPECT_FLOAT_EQ(ema.averaged().at("weight").item(), 1.0f);
  model.weight.data()[0] = 3.0f;
  ema.step(model);  // decay_at(1) = 0
  EXPECT_FLOAT_EQ(ema.averaged().at("weight").item(), 3.0f);
  model.weight.data()[0] = 5.0f;
  ema.step(model);  // decay_at(2)
  const double d = 1.0 - std::pow(2.0, -0.75);
  EXPECT_NEAR(ema.averaged().at("weight").item(), d * 3.0 + (1 - d) * 5.0, 1e-6);
  EXPECT_DOUBLE_EQ(ema.decay(), d);
  EXPECT_EQ(ema.optimization_step(), 3);
  nn_core::Linear copy(1, 1, g);
  ema.copy_to(copy);
  EXPECT_FLOAT_EQ(copy.weight.item(), ema.averaged().at("weight").item());
}

TEST(EMAModel, RejectsAnotherArchitecture) {
  nn_core::Generator g(3);
  nn_core::Linear model(2, 2, g);
  nn_core::Linear other(3, 2, g);
  nn_core::EMAModel ema(model);
  EXPECT_THROW(ema.step(other), std::invalid_argument);
  EXPECT_THROW(nn_core::EMAModel(model, {0, 1.0, 0.75, 0.5, 0.1}), std::invalid_argument);
}
