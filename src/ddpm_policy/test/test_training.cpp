#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "ddpm_policy/training.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(Training, EmaOptionsGiveDiffusionPolicysPowerLaw) {
  const Config config;
  nn_core::Generator generator(1);
  const nn_core::Linear model(1, 1, generator);
  const nn_core::EMAModel ema(model, ema_options(config));
  EXPECT_EQ(ema.decay_at(0), 0.0);
  EXPECT_EQ(ema.decay_at(1), 0.0);
  EXPECT_NEAR(ema.decay_at(2), 0.405, 1e-3);      // s = 1
  EXPECT_NEAR(ema.decay_at(11), 0.834, 1e-3);     // s = 10
  EXPECT_NEAR(ema.decay_at(101), 0.969, 1e-3);    // s = 100
  EXPECT_NEAR(ema.decay_at(1001), 0.9944, 1e-4);  // s = 1000
  EXPECT_EQ(ema.decay_at(100000000), static_cast<double>(config.ema_max_decay));
}

std::vector<Trajectory> two_episodes() {
  Rng rng(1);
  return {{standard_normal(12, 3, rng), standard_normal(12, 2, rng)},
          {standard_normal(9, 3, rng), standard_normal(9, 2, rng)}};
}

TrainRequest small_request() {
  TrainRequest request;
  request.config.n_layer = 1;
  request.config.n_head = 2;
  request.config.n_emb = 16;
  request.config.horizon = 4;
  request.config.action_steps = 2;
  request.config.epochs = 3;
  request.config.batch_size = 4;
  request.config.warmup_steps = 2;
  request.config.log_every_steps = 5;
  request.trajectories = two_episodes();
  return request;
}

TEST(Training, TakesDimensionsFromTheDataAndPrintsProgress) {
  TrainRequest request = small_request();
  std::ostringstream progress;
  request.progress = &progress;
  const TrainResult result = train(request);
  EXPECT_EQ(result.state.config.obs_dim, 3);
  EXPECT_EQ(result.state.config.action_dim, 2);
  // Windows start at -1 .. L - 4 + 1: 11 + 8 = 19, so 5 batches of <= 4 per epoch.
  EXPECT_EQ(result.state.step, 15);
  EXPECT_EQ(result.epoch_losses.size(), 3u);
  EXPECT_THAT(progress.str(), HasSubstr("epoch 1/3 step 5/15 loss "));
  EXPECT_THAT(progress.str(), HasSubstr("steps/s ETA"));
}

TEST(Training, RejectsMismatchedDimensionsAndTooLongWarmups) {
  TrainRequest request = small_request();
  request.config.obs_dim = 4;
  EXPECT_THAT([&] { train(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("config expects obs_dim 4")));
  request = small_request();
  request.config.warmup_steps = 1000;
  EXPECT_THAT([&] { train(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("warmup_steps (1000) exceeds")));
}

TEST(Training, NonFiniteLossReportsTheStep) {
  TrainRequest request = small_request();
  request.config.learning_rate = 1e30f;
  request.config.warmup_steps = 0;
  try {
    train(request);
    FAIL() << "expected Diverged";
  } catch (const Diverged& diverged) {
    EXPECT_GE(diverged.step, 1);
    EXPECT_THAT(diverged.what(), HasSubstr("training diverged at step"));
  }
}

}  // namespace
}  // namespace ddpm_policy
