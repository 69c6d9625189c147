#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ddpm_policy/mlp_bc.hpp"
#include "ddpm_policy/random.hpp"
#include "nn_core/safetensors.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

// The demonstrator: a smooth map from 3 observation features to 2 action features whose ranges
// differ from [-1, 1], so the normalisers matter.
Eigen::VectorXf expert(const Eigen::VectorXf& obs) {
  Eigen::VectorXf action(2);
  action << 2.0f * obs(0) - obs(1) + 0.5f, std::sin(2.0f * obs(2)) * 0.3f;
  return action;
}

std::vector<Trajectory> expert_trajectories(int count, int length, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Trajectory> trajectories;
  for (int e = 0; e < count; ++e) {
    Trajectory t{standard_normal(length, 3, rng), RowMatrix(length, 2)};
    for (int k = 0; k < length; ++k) t.actions.row(k) = expert(t.observations.row(k)).transpose();
    trajectories.push_back(t);
  }
  return trajectories;
}

MlpBcTrainRequest small_request() {
  MlpBcTrainRequest request;
  request.config.hidden = {64, 64};
  request.config.learning_rate = 3e-3f;
  request.config.batch_size = 32;
  request.config.epochs = 60;
  request.config.seed = 7;
  request.trajectories = expert_trajectories(20, 25, 1);
  return request;
}

float held_out_error(const MlpBcPolicy& policy) {
  float worst = 0.0f;
  for (const Trajectory& t : expert_trajectories(5, 20, 99)) {
    for (int k = 0; k < t.observations.rows(); ++k) {
      const Eigen::VectorXf obs = t.observations.row(k).transpose();
      // Inside the training range only: min-max normalisation and tanh bound the output.
      if (obs.cwiseAbs().maxCoeff() > 1.5f) continue;
      worst = std::max(worst, (policy.act(obs) - expert(obs)).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

TEST(MlpBc, LearnsTheDemonstratorsMap) {
  const MlpBcTrainResult result = train_mlp_bc(small_request());
  ASSERT_EQ(result.epoch_losses.size(), 60u);
  EXPECT_LT(result.epoch_losses.back(), 0.05f * result.epoch_losses.front());
  EXPECT_EQ(result.policy.config().obs_dim, 3);
  EXPECT_EQ(result.policy.config().action_dim, 2);
  EXPECT_LT(held_out_error(result.policy), 0.25f);  // the actions span about 8
}

TEST(MlpBc, SameSeedSameWeightsOtherSeedOtherWeights) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 3;
  const MlpBcTrainResult a = train_mlp_bc(request);
  const MlpBcTrainResult b = train_mlp_bc(request);
  request.config.seed = 8;
  const MlpBcTrainResult c = train_mlp_bc(request);
  const Eigen::VectorXf obs = Eigen::Vector3f(0.1f, -0.2f, 0.3f);
  EXPECT_EQ(a.epoch_losses, b.epoch_losses);
  EXPECT_EQ(a.policy.act(obs), b.policy.act(obs));
  EXPECT_NE(a.policy.act(obs), c.policy.act(obs));
}

TEST(MlpBc, SaveAndLoadActIdentically) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 2;
  const MlpBcTrainResult trained = train_mlp_bc(request);
  const std::string path =
      (std::filesystem::temp_directory_path() / "ddpm_policy_test_mlp_bc.safetensors").string();
  trained.policy.save(path);
  const MlpBcPolicy loaded = MlpBcPolicy::load(path);
  EXPECT_EQ(loaded.config().hidden, (std::vector<int>{64, 64}));
  EXPECT_EQ(loaded.config().learning_rate, 3e-3f);
  EXPECT_EQ(loaded.config().seed, 7u);
  for (const Trajectory& t : expert_trajectories(1, 5, 3)) {
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXf obs = t.observations.row(k).transpose();
      EXPECT_EQ(loaded.act(obs), trained.policy.act(obs));
    }
  }
}

TEST(MlpBc, TrainingResumedFromItsCheckpointEndsWithTheSameWeights) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 5;
  const MlpBcTrainResult uninterrupted = train_mlp_bc(request);
  const std::filesystem::path checkpoint =
      std::filesystem::temp_directory_path() / "ddpm_policy_test_mlp_bc_resume.safetensors";
  std::filesystem::remove(checkpoint);
  request.checkpoint_path = checkpoint.string();
  request.stop_after_epoch = 2;
  const MlpBcTrainResult stopped = train_mlp_bc(request);
  EXPECT_EQ(stopped.epoch_losses.size(), 2u);
  ASSERT_TRUE(std::filesystem::exists(checkpoint));

  request.stop_after_epoch = 0;
  const MlpBcTrainResult resumed = train_mlp_bc(request);
  EXPECT_EQ(resumed.first_epoch, 2);
  EXPECT_EQ(resumed.epoch_losses, uninterrupted.epoch_losses);
  for (const Trajectory& t : expert_trajectories(1, 5, 3)) {
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXf obs = t.observations.row(k).transpose();
      EXPECT_EQ(resumed.policy.act(obs), uninterrupted.policy.act(obs));
    }
  }
  std::filesystem::remove(checkpoint);
}

TEST(MlpBc, ACheckpointOfAnotherTrainingIsRejectedByName) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 3;
  const std::filesystem::path checkpoint =
      std::filesystem::temp_directory_path() / "ddpm_policy_test_mlp_bc_other.safetensors";
  std::filesystem::remove(checkpoint);
  request.checkpoint_path = checkpoint.string();
  request.stop_after_epoch = 1;
  train_mlp_bc(request);

  MlpBcTrainRequest other_config = request;
  other_config.config.learning_rate = 1e-3f;
  EXPECT_THAT([&] { train_mlp_bc(other_config); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  checkpoint.string() + ": metadata config.learning_rate is '0.00300000003'"
                                        ", this training's is '0.00100000005'")));
  MlpBcTrainRequest other_data = request;
  other_data.trajectories = expert_trajectories(20, 25, 2);
  EXPECT_THAT([&] { train_mlp_bc(other_data); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "normalizer.action.offset differs from the data's: it belongs to another training; "
                  "delete it to start again")));
  nn_core::Checkpoint file = nn_core::load_safetensors(checkpoint.string());
  file.metadata["train.epoch"] = "7";
  nn_core::save_safetensors(checkpoint.string(), file);
  EXPECT_THAT([&] { train_mlp_bc(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("train.epoch must be in [1, 3]")));
  std::filesystem::remove(checkpoint);
}

TEST(MlpBc, RejectsBadConfigAndData) {
  MlpBcTrainRequest request = small_request();
  request.config.hidden = {};
  EXPECT_THAT([&] { train_mlp_bc(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("hidden must be at least one")));
  request = small_request();
  request.config.learning_rate = 0.0f;
  EXPECT_THAT([&] { train_mlp_bc(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("learning_rate must be")));
  request = small_request();
  request.config.obs_dim = 4;
  EXPECT_THAT([&] { train_mlp_bc(request); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("config expects obs_dim 4")));
  request = small_request();
  request.trajectories.clear();
  EXPECT_THROW(train_mlp_bc(request), std::invalid_argument);
}

TEST(MlpBc, RejectsBadObservations) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 1;
  const MlpBcPolicy policy = train_mlp_bc(request).policy;
  EXPECT_THAT([&] { policy.act(Eigen::VectorXf::Zero(4)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("must have 3 finite entries")));
  EXPECT_THAT([&] { policy.act(Eigen::Vector3f(0.0f, NAN, 0.0f)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("not all finite")));
}

TEST(MlpBc, LoadNamesTheFileAndWhatIsWrong) {
  MlpBcTrainRequest request = small_request();
  request.config.epochs = 1;
  const MlpBcPolicy policy = train_mlp_bc(request).policy;
  const std::string path =
      (std::filesystem::temp_directory_path() / "ddpm_policy_test_mlp_bc_bad.safetensors").string();
  policy.save(path);
  nn_core::Checkpoint file = nn_core::load_safetensors(path);

  nn_core::Checkpoint wrong_format = file;
  wrong_format.metadata["format"] = "ddpm_policy.checkpoint.v2";
  nn_core::save_safetensors(path, wrong_format);
  EXPECT_THAT([&] { MlpBcPolicy::load(path); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(path + ": metadata format must be ddpm_policy.mlp_bc.v1")));

  nn_core::Checkpoint bad_hidden = file;
  bad_hidden.metadata["config.hidden"] = "64,x";
  nn_core::save_safetensors(path, bad_hidden);
  EXPECT_THAT([&] { MlpBcPolicy::load(path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("metadata config.hidden must be")));

  nn_core::Checkpoint missing_weight = file;
  missing_weight.tensors.erase("model.2.weight");
  nn_core::save_safetensors(path, missing_weight);
  EXPECT_THAT([&] { MlpBcPolicy::load(path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(path + ": model.* weights")));

  nn_core::Checkpoint missing_normalizer = file;
  missing_normalizer.tensors.erase("normalizer.action.offset");
  nn_core::save_safetensors(path, missing_normalizer);
  EXPECT_THAT(
      [&] { MlpBcPolicy::load(path); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("missing tensor normalizer.action.offset")));
}

}  // namespace
}  // namespace ddpm_policy
