// Learning tests: the whole stack (dataset, transformer, training, samplers, executor) must fit
// small targets. Sizes are chosen to take a few seconds each in Release.
#include <gtest/gtest.h>

#include <cmath>

#include "ddpm_policy/diffusion_planner.hpp"
#include "ddpm_policy/diffusion_transformer.hpp"
#include "ddpm_policy/training.hpp"

namespace ddpm_policy {
namespace {

Config small_model_config() {
  Config config;
  config.n_layer = 2;
  config.n_head = 2;
  config.n_emb = 32;
  config.p_drop_attn = 0.0f;
  config.learning_rate = 2e-3f;
  config.warmup_steps = 50;
  config.batch_size = 128;
  config.weight_decay = 1e-3f;
  config.log_every_steps = 1000000;
  config.seed = 1;
  return config;
}

/// Fraction of samples nearest to mode a (vs mode b), and fraction within `radius` of a mode.
struct ModeStats {
  double share_a;
  double near;
};

ModeStats mode_stats(const RowMatrix& samples, const Eigen::RowVector2f& a,
                     const Eigen::RowVector2f& b, float radius) {
  int closer_to_a = 0;
  int near = 0;
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    const float da = (samples.row(i) - a).norm();
    const float db = (samples.row(i) - b).norm();
    closer_to_a += da < db;
    near += std::min(da, db) < radius;
  }
  return {static_cast<double>(closer_to_a) / samples.rows(),
          static_cast<double>(near) / samples.rows()};
}

TEST(Learning, BimodalTargetKeepsBothModesWithDdpmAndDdim) {
  // Unconditional 2-D target: two Gaussian blobs (std 0.05) at (-1, 0.5) and (1, -0.5), equal
  // weight. The observation is constant, so the model must represent the two modes themselves.
  Config config = small_model_config();
  config.obs_steps = 1;
  config.horizon = 1;
  config.action_steps = 1;
  config.epochs = 120;
  Rng rng(3);
  Trajectory data;
  data.observations = RowMatrix::Zero(2048, 1);
  data.actions = standard_normal(2048, 2, rng) * 0.05f;
  const Eigen::RowVector2f mode_a(-1.0f, 0.5f);
  const Eigen::RowVector2f mode_b(1.0f, -0.5f);
  for (Eigen::Index i = 0; i < 2048; ++i) data.actions.row(i) += i % 2 == 0 ? mode_a : mode_b;

  TrainRequest request;
  request.config = config;
  request.trajectories = {data};
  const TrainResult result = train(request);
  EXPECT_LT(result.epoch_losses.back(), result.epoch_losses.front());

  const TrainingState& state = result.state;
  TransformerNoisePredictor predictor(state.ema_model);
  const NoiseSchedule schedule = NoiseSchedule::from_config(state.config);
  const RowMatrix cond = state.normalizer.obs.normalize(RowMatrix::Zero(1000, 1));
  SampleRequest sample_request;
  sample_request.batch = 1000;
  sample_request.horizon = 1;
  sample_request.action_dim = 2;
  for (const SamplerKind kind : {SamplerKind::kDdpm, SamplerKind::kDdim}) {
    sample_request.kind = kind;
    sample_request.inference_steps = kind == SamplerKind::kDdpm ? 100 : 20;
    Rng sample_rng(11);
    const RowMatrix samples = state.normalizer.action.unnormalize(
        sample(schedule, predictor, cond, sample_request, sample_rng));
    const ModeStats stats = mode_stats(samples, mode_a, mode_b, 0.25f);
    const char* name = kind == SamplerKind::kDdpm ? "DDPM" : "DDIM";
    EXPECT_GT(stats.share_a, 0.35) << name;
    EXPECT_LT(stats.share_a, 0.65) << name;
    EXPECT_GT(stats.near, 0.9) << name;
  }
}

TEST(Learning, ConditionalMultimodalToyIsFittedThroughTheExecutor) {
  // Each episode holds its observation o ~ U(-1, 1) fixed and repeats the action
  // a = s * (1, sin 2o), with s = +1 or -1 chosen per episode: the policy must learn the map
  // from o and keep the two choices apart instead of averaging them to (0, 0).
  Config config = small_model_config();
  config.obs_steps = 1;
  config.horizon = 1;
  config.action_steps = 1;
  config.epochs = 150;
  config.learning_rate = 3e-3f;
  Rng data_generator(5);
  std::vector<Trajectory> episodes;
  for (int e = 0; e < 200; ++e) {
    const float o = 2.0f * data_generator.uniform() - 1.0f;
    const float s = e % 2 == 0 ? 1.0f : -1.0f;
    Trajectory episode;
    episode.observations = RowMatrix::Constant(8, 1, o);
    episode.actions.resize(8, 2);
    episode.actions.col(0).setConstant(s);
    episode.actions.col(1).setConstant(s * std::sin(2.0f * o));
    episodes.push_back(episode);
  }
  TrainRequest request;
  request.config = config;
  request.trajectories = episodes;
  const TrainResult result = train(request);

  const TrainingState& state = result.state;
  auto planner = std::make_shared<DiffusionPlanner>(
      state.config, state.normalizer, std::make_shared<TransformerNoisePredictor>(state.ema_model));
  RecedingHorizonExecutor executor(planner,
                                   {config.obs_steps, config.horizon, config.action_steps});
  double total_error = 0.0;
  int positive = 0;
  constexpr int kEpisodes = 100;
  for (int i = 0; i < kEpisodes; ++i) {
    const float o = -0.9f + 1.8f * static_cast<float>(i) / (kEpisodes - 1);
    executor.reset(static_cast<uint64_t>(i));
    const Eigen::Vector2f action = executor.act(Eigen::VectorXf::Constant(1, o));
    const Eigen::Vector2f target(1.0f, std::sin(2.0f * o));
    const bool chose_positive = (action - target).norm() < (action + target).norm();
    positive += chose_positive;
    total_error += (action - (chose_positive ? target : Eigen::Vector2f(-target))).norm();
  }
  EXPECT_LT(total_error / kEpisodes, 0.15);
  EXPECT_GT(positive, 30);
  EXPECT_LT(positive, 70);
}

}  // namespace
}  // namespace ddpm_policy
