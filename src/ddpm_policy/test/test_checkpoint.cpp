#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ddpm_policy/checkpoint.hpp"
#include "ddpm_policy/training.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ddpm_policy_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

TrainRequest tiny_request(const std::string& output_dir, float dropout = 0.1f) {
  TrainRequest request;
  request.config.n_layer = 1;
  request.config.n_head = 2;
  request.config.n_emb = 16;
  request.config.horizon = 4;
  request.config.action_steps = 2;
  request.config.p_drop_attn = dropout;
  request.config.epochs = 4;
  request.config.batch_size = 8;
  request.config.warmup_steps = 3;
  request.config.checkpoint_every_epochs = 1;
  request.config.log_every_steps = 2;
  Rng rng(2);
  for (int e = 0; e < 3; ++e) {
    request.trajectories.push_back(
        {standard_normal(10, 3, rng), standard_normal(10, 2, rng) * 3.0f});
  }
  request.output_dir = output_dir;
  return request;
}

void expect_same_weights(const DiffusionTransformer& a, const DiffusionTransformer& b) {
  const nn_core::StateDict sa = a.state_dict();
  const nn_core::StateDict sb = b.state_dict();
  ASSERT_EQ(sa.size(), sb.size());
  for (const auto& entry : sa) {
    EXPECT_EQ(entry.second.to_vector(), sb.at(entry.first).to_vector()) << entry.first;
  }
}

TEST(Checkpoint, RoundTripKeepsModelEmaNormaliserAndCounters) {
  const std::string dir = fresh_dir("round_trip");
  const TrainResult result = train(tiny_request(dir));
  const TrainingState loaded = load_checkpoint(dir + "/checkpoint.safetensors");
  EXPECT_EQ(loaded.epoch, 4);
  EXPECT_EQ(loaded.step, result.state.step);
  EXPECT_EQ(loaded.config.n_emb, 16);
  EXPECT_EQ(loaded.config.obs_dim, 3);
  expect_same_weights(*loaded.model, *result.state.model);
  expect_same_weights(*loaded.ema_model, *result.state.ema_model);
  EXPECT_EQ(loaded.normalizer.obs.scale(), result.state.normalizer.obs.scale());
  EXPECT_EQ(loaded.normalizer.action.offset(), result.state.normalizer.action.offset());
  EXPECT_FALSE(loaded.optimizer_state.tensors.empty());
  std::ifstream log(dir + "/loss.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header, "epoch,step,loss,lr");

  auto policy = load_policy(dir + "/checkpoint.safetensors");
  policy->reset(7);
  const Eigen::VectorXf action = policy->act(Eigen::VectorXf::Zero(3));
  EXPECT_EQ(action.size(), 2);
  EXPECT_TRUE(action.allFinite());
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ResumedRunWithDropoutIsBitIdenticalToAnUninterruptedOne) {
  // Dropout on the embeddings and in every attention and residual branch: the checkpoint must
  // carry the generators, the optimiser moments and the EMA's update count.
  const auto request = [](const std::string& dir) {
    TrainRequest r = tiny_request(dir, 0.2f);
    r.config.p_drop_emb = 0.1f;
    return r;
  };
  const std::string straight_dir = fresh_dir("straight");
  const TrainResult straight = train(request(straight_dir));

  const std::string resumed_dir = fresh_dir("resumed");
  TrainRequest first_half = request(resumed_dir);
  first_half.stop_after_epoch = 2;
  const TrainResult first = train(first_half);
  EXPECT_EQ(first.state.epoch, 2);
  EXPECT_EQ(first.epoch_losses[0], straight.epoch_losses[0]);
  EXPECT_EQ(first.epoch_losses[1], straight.epoch_losses[1]);
  TrainRequest second_half = request(resumed_dir);
  second_half.resume = true;
  const TrainResult resumed = train(second_half);

  EXPECT_EQ(resumed.first_epoch, 2);
  EXPECT_EQ(resumed.state.step, straight.state.step);
  ASSERT_EQ(resumed.epoch_losses.size(), 2u);
  EXPECT_EQ(resumed.epoch_losses[0], straight.epoch_losses[2]);
  EXPECT_EQ(resumed.epoch_losses[1], straight.epoch_losses[3]);
  expect_same_weights(*resumed.state.model, *straight.state.model);
  expect_same_weights(*resumed.state.ema_model, *straight.state.ema_model);
  EXPECT_EQ(resumed.state.ema_state.metadata, straight.state.ema_state.metadata);
  EXPECT_EQ(resumed.state.model->extra_state(), straight.state.model->extra_state());
  EXPECT_EQ(resumed.state.optimizer_state.metadata, straight.state.optimizer_state.metadata);
  for (const auto& [name, tensor] : straight.state.optimizer_state.tensors) {
    EXPECT_EQ(resumed.state.optimizer_state.tensors.at(name).to_vector(), tensor.to_vector())
        << name;
  }
  std::ifstream straight_log(straight_dir + "/loss.csv"), resumed_log(resumed_dir + "/loss.csv");
  const std::string straight_text((std::istreambuf_iterator<char>(straight_log)),
                                  std::istreambuf_iterator<char>());
  const std::string resumed_text((std::istreambuf_iterator<char>(resumed_log)),
                                 std::istreambuf_iterator<char>());
  EXPECT_EQ(resumed_text, straight_text);

  TrainRequest other_periods = request(resumed_dir);
  other_periods.resume = true;
  other_periods.config.log_every_steps = 7;  // bookkeeping may change on resume
  EXPECT_EQ(train(other_periods).state.step, straight.state.step);

  TrainRequest changed = request(resumed_dir);
  changed.resume = true;
  changed.config.n_emb = 32;
  EXPECT_THAT([&] { train(changed); }, ThrowsMessage<std::invalid_argument>(HasSubstr(
                                           "cannot resume with a different config: "
                                           "config.n_emb (checkpoint 16, requested 32)")));
  std::filesystem::remove_all(straight_dir);
  std::filesystem::remove_all(resumed_dir);
}

TEST(Checkpoint, CorruptFilesAreRejectedNamingThePath) {
  const std::string dir = fresh_dir("corrupt");
  train(tiny_request(dir));
  const std::string path = dir + "/checkpoint.safetensors";
  const nn_core::Checkpoint good = nn_core::load_safetensors(path);

  const std::string truncated = dir + "/truncated.safetensors";
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THAT([&] { load_checkpoint(truncated); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(truncated)));

  nn_core::Checkpoint no_normalizer = good;
  no_normalizer.tensors.erase("normalizer.action.scale");
  const std::string missing = dir + "/missing.safetensors";
  nn_core::save_safetensors(missing, no_normalizer);
  EXPECT_THAT([&] { load_checkpoint(missing); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(missing + ": missing tensor normalizer.action.scale")));

  nn_core::Checkpoint wrong_shape = good;
  wrong_shape.tensors["ema.head.weight"] = nn_core::Tensor::zeros(nn_core::Shape({3, 16}));
  const std::string reshaped = dir + "/reshaped.safetensors";
  nn_core::save_safetensors(reshaped, wrong_shape);
  EXPECT_THAT([&] { load_checkpoint(reshaped); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ema.* weights")));

  nn_core::Checkpoint no_ema_step = good;
  no_ema_step.metadata.erase("ema.optimization_step");
  const std::string stepless = dir + "/stepless.safetensors";
  nn_core::save_safetensors(stepless, no_ema_step);
  EXPECT_THAT([&] { load_checkpoint(stepless); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(stepless + ": ema.* state: EMAModel::load_state_dict:\n  missing "
                                       "metadata 'optimization_step'")));

  nn_core::Checkpoint bad_generator = good;
  ASSERT_EQ(bad_generator.metadata.count("model.drop.generator"), 1u);
  bad_generator.metadata["model.drop.generator"] = "xoshiro256** 1 2";
  const std::string garbled = dir + "/garbled.safetensors";
  nn_core::save_safetensors(garbled, bad_generator);
  EXPECT_THAT(
      [&] { load_checkpoint(garbled); },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          garbled + ": model.* generator metadata: load_extra_state:\n  'drop.generator'")));

  nn_core::Checkpoint foreign = good;
  foreign.metadata["format"] = "something.else";
  const std::string other = dir + "/other.safetensors";
  nn_core::save_safetensors(other, foreign);
  EXPECT_THAT([&] { load_checkpoint(other); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("metadata format must be")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddpm_policy
