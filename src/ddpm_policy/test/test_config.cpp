#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ddpm_policy/config.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

Config valid_config() {
  Config config;
  config.obs_dim = 25;
  config.action_dim = 7;
  return config;
}

TEST(Config, DefaultsMatchDiffusionPolicyTransformerLowDim) {
  const Config config = valid_config();
  EXPECT_EQ(config.obs_steps, 2);
  EXPECT_EQ(config.horizon, 16);
  EXPECT_EQ(config.action_steps, 8);
  EXPECT_EQ(config.train_timesteps, 100);
  EXPECT_EQ(config.beta_schedule, BetaSchedule::kSquaredCosCapV2);
  EXPECT_FLOAT_EQ(config.learning_rate, 1e-4f);
  EXPECT_FLOAT_EQ(config.adam_beta2, 0.95f);
  EXPECT_FLOAT_EQ(config.weight_decay, 1e-3f);
  EXPECT_FLOAT_EQ(config.ema_power, 0.75f);
  EXPECT_EQ(config.first_executed_action(), 1);
  EXPECT_EQ(config.pad_before(), 1);
  EXPECT_EQ(config.pad_after(), 7);
  EXPECT_NO_THROW(config.validate());
}

TEST(Config, RejectsMissingDimensionsNamingTheField) {
  Config config;
  EXPECT_THAT([&] { config.validate("feeding.yaml"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("feeding.yaml: obs_dim must be > 0")));
}

TEST(Config, RejectsExecutedActionsBeyondThePlan) {
  Config config = valid_config();
  config.action_steps = 16;
  EXPECT_THAT([&] { config.validate(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("action_steps must be <= horizon")));
}

TEST(Config, RejectsWidthNotDivisibleByHeads) {
  Config config = valid_config();
  config.n_emb = 130;
  EXPECT_THAT([&] { config.validate(); }, ThrowsMessage<std::invalid_argument>(
                                              HasSubstr("n_emb must be a multiple of n_head")));
}

TEST(Config, DdpmNeedsEveryTrainingStepWhileDdimAcceptsFewer) {
  Config config = valid_config();
  config.inference_steps = 10;
  EXPECT_THAT([&] { config.validate(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("inference_steps")));
  config.sampler = SamplerKind::kDdim;
  EXPECT_NO_THROW(config.validate());
  config.inference_steps = 101;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace ddpm_policy
