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

TEST(EMAModel, StateDictRestartsAtTheSavedStepExactly) {
  nn_core::Generator g(4);
  nn_core::Linear model(3, 2, g);
  nn_core::EMAModel straight(model);
  nn_core::EMAModel first(model);
  auto perturb = [&model](int k) {
    for (Tensor& p : model.parameters()) {
      for (int64_t i = 0; i < p.numel(); ++i) p.data()[i] += 0.1f * static_cast<float>(k + i);
    }
  };
  for (int k = 0; k < 4; ++k) {
    perturb(k);
    straight.step(model);
    first.step(model);
  }
  const nn_core::Checkpoint saved = first.state_dict();
  EXPECT_EQ(saved.metadata.at("optimization_step"), "4");

  nn_core::Linear fresh(3, 2, g);  // other weights: everything must come from the checkpoint
  nn_core::EMAModel resumed(fresh);
  resumed.load_state_dict(saved);
  EXPECT_EQ(resumed.optimization_step(), 4);
  EXPECT_EQ(resumed.decay(), first.decay());
  for (int k = 4; k < 9; ++k) {
    perturb(k);
    straight.step(model);
    resumed.step(model);
  }
  EXPECT_EQ(resumed.optimization_step(), straight.optimization_step());
  for (const auto& [name, tensor] : straight.averaged()) {
    EXPECT_EQ(resumed.averaged().at(name).to_vector(), tensor.to_vector()) << name;
  }
}

TEST(EMAModel, LoadStateDictRejectsMismatchesWithoutChanges) {
  nn_core::Generator g(5);
  nn_core::Linear model(2, 2, g);
  nn_core::EMAModel ema(model);
  ema.step(model);
  const std::vector<float> before = ema.averaged().at("weight").to_vector();
  nn_core::Checkpoint bad = ema.state_dict();
  bad.tensors.erase("bias");
  bad.tensors["weight"] = Tensor::zeros(nn_core::Shape{3, 2});
  bad.tensors["extra"] = Tensor::zeros(nn_core::Shape{1});
  bad.metadata["optimization_step"] = "-2";
  try {
    ema.load_state_dict(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("missing tensor 'bias'"), std::string::npos) << message;
    EXPECT_NE(message.find("'weight': expected shape"), std::string::npos) << message;
    EXPECT_NE(message.find("unexpected tensor 'extra'"), std::string::npos) << message;
    EXPECT_NE(message.find("'optimization_step' must be a non-negative integer"), std::string::npos)
        << message;
  }
  nn_core::Checkpoint no_step = ema.state_dict();
  no_step.metadata.clear();
  EXPECT_THROW(ema.load_state_dict(no_step), std::invalid_argument);
  EXPECT_EQ(ema.optimization_step(), 1);
  EXPECT_EQ(ema.averaged().at("weight").to_vector(), before);
}
