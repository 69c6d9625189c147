#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ppo/bundled_envs.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/pendulum.hpp"
#include "ppo/trainer.hpp"

namespace {

// Tiny Pendulum run: 2 envs x 64 steps, 6 updates; episodes (200 steps) span updates, so resume
// must replay episodes in progress.
ppo::Config tiny_config() {
  ppo::Config config;
  config.env = "pendulum";
  config.seed = 11;
  config.num_envs = 2;
  config.num_steps = 64;
  config.num_minibatches = 4;
  config.update_epochs = 2;
  config.total_timesteps = 6 * 128;
  config.actor_hidden = {16, 16};
  config.critic_hidden = {16, 16};
  config.learning_rate = 1e-3;
  return config;
}

struct RunRecord {
  std::vector<std::vector<float>> parameters;
  std::vector<ppo::UpdateStats> updates;
  std::vector<std::pair<std::uint64_t, std::vector<float>>> episodes;  // seed, actions
};

void record_updates(ppo::Trainer& trainer, RunRecord& record) {
  trainer.set_update_callback(
      [&record](const ppo::UpdateStats& s) { record.updates.push_back(s); });
  trainer.set_trajectory_hook(
      [&record](const ppo::Trajectory& t) { record.episodes.emplace_back(t.seed, t.actions); });
}

void record_parameters(ppo::Trainer& trainer, RunRecord& record) {
  for (const auto& p : trainer.policy().network().parameters())
    record.parameters.push_back(p.to_vector());
}

RunRecord uninterrupted(const ppo::Config& config) {
  ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
  RunRecord record;
  record_updates(trainer, record);
  trainer.train();
  record_parameters(trainer, record);
  return record;
}

void expect_same_update(const ppo::UpdateStats& a, const ppo::UpdateStats& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.env_steps, b.env_steps);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.policy_loss, b.policy_loss);
  EXPECT_EQ(a.value_loss, b.value_loss);
  EXPECT_EQ(a.approx_kl, b.approx_kl);
  EXPECT_EQ(a.explained_variance, b.explained_variance);
  EXPECT_EQ(a.learning_rate, b.learning_rate);
}

}  // namespace

TEST(Trainer, SameSeedGivesTheSameRunWhateverTheThreadCount) {
  ppo::Config config = tiny_config();
  const RunRecord a = uninterrupted(config);
  config.num_threads = 2;
  const RunRecord b = uninterrupted(config);
  EXPECT_EQ(a.parameters, b.parameters);
  ASSERT_EQ(a.updates.size(), 6u);
  for (std::size_t i = 0; i < a.updates.size(); ++i) expect_same_update(a.updates[i], b.updates[i]);
  config.seed = 12;
  EXPECT_NE(uninterrupted(config).parameters, a.parameters);
}

TEST(Trainer, ResumedRunContinuesExactlyAsAnUninterruptedOne) {
  const ppo::Config config = tiny_config();
  const RunRecord straight = uninterrupted(config);

  const std::string path = testing::TempDir() + "ppo_resume.safetensors";
  RunRecord first_half;
  {
    ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
    record_updates(trainer, first_half);
    trainer.train_until(3);
    trainer.save_checkpoint(path);
  }
  RunRecord second_half;
  ppo::Trainer resumed(config, ppo::bundled_env_factory(config.env));
  record_updates(resumed, second_half);
  resumed.load_checkpoint(path);
  EXPECT_EQ(resumed.iteration(), 3);
  resumed.train();
  record_parameters(resumed, second_half);

  EXPECT_EQ(second_half.parameters, straight.parameters);
  ASSERT_EQ(second_half.updates.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    expect_same_update(second_half.updates[i], straight.updates[3 + i]);
  // Every episode finishes once, with the same actions, across the two halves.
  std::vector<std::pair<std::uint64_t, std::vector<float>>> joined = first_half.episodes;
  joined.insert(joined.end(), second_half.episodes.begin(), second_half.episodes.end());
  EXPECT_EQ(joined, straight.episodes);
  EXPECT_FALSE(straight.episodes.empty());
}

TEST(Trainer, RefusesACheckpointOfADifferentConfig) {
  const ppo::Config config = tiny_config();
  const std::string path = testing::TempDir() + "ppo_other_config.safetensors";
  {
    ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
    trainer.train_until(1);
    trainer.save_checkpoint(path);
  }
  ppo::Config other = config;
  other.gamma = 0.95;
  ppo::Trainer trainer(other, ppo::bundled_env_factory(other.env));
  EXPECT_THAT([&] { trainer.load_checkpoint(path); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(testing::HasSubstr(path), testing::HasSubstr("gamma"))));
}

TEST(Trainer, RejectsAnInvalidConfig) {
  ppo::Config config = tiny_config();
  config.num_minibatches = 5;
  EXPECT_THAT([&] { ppo::Trainer(config, ppo::bundled_env_factory(config.env)); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("num_minibatches")));
}

// The learning test: PointReach from a random policy (success well under 50 %) to nearly always
// reaching the goal with the deterministic policy, in a few seconds.
TEST(Trainer, LearnsPointReach) {
  const ppo::Config config = ppo::load_config(std::string(PPO_CONFIG_DIR) + "/point_reach.yaml");
  const ppo::EnvFactory make_env = ppo::bundled_env_factory(config.env);
  ppo::Trainer trainer(config, make_env);
  ppo::EvalRequest request;
  request.seeds = ppo::seed_range(5000, 100);
  request.num_envs = 100;
  const double before = ppo::evaluate(trainer.policy(), make_env, request).success_rate();
  const auto start = std::chrono::steady_clock::now();
  trainer.train();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ppo::EvalReport after = ppo::evaluate(trainer.policy(), make_env, request);
  std::cout << "PointReach success " << before << " -> " << after.success_rate() << ", return "
            << after.mean_return() << ", " << seconds << " s\n";
  EXPECT_LT(before, 0.5);
  EXPECT_GE(after.success_rate(), 0.95);
}

TEST(Trainer, UpdateStatsSummariseTheInfoOfTheEpisodesLastSteps) {
  ppo::Config config = tiny_config();
  config.env = "point_reach";  // 50-step episodes that report "distance" besides "success"
  ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
  std::vector<double> distances;  // of the episodes finished since the last update
  std::int64_t updates_with_episodes = 0;
  trainer.set_trajectory_hook([&](const ppo::Trajectory& t) {
    ASSERT_EQ(t.final_info.size(), 2u);
    EXPECT_EQ(t.final_info[0].first, "success");
    EXPECT_EQ(t.final_info[1].first, "distance");
    distances.push_back(t.final_info[1].second);
  });
  trainer.set_update_callback([&](const ppo::UpdateStats& s) {
    if (distances.empty()) {
      EXPECT_TRUE(s.episode_end_info.empty());
      return;
    }
    ++updates_with_episodes;
    ASSERT_EQ(s.episode_end_info.size(), 1u) << "success is summarised by success_rate alone";
    const ppo::EpisodeEndInfo& info = s.episode_end_info[0];
    EXPECT_EQ(info.key, "distance");
    EXPECT_EQ(info.episodes, s.episodes_in_update);
    EXPECT_EQ(info.episodes, static_cast<std::int64_t>(distances.size()));
    double sum = 0.0;
    for (const double d : distances) sum += d;
    EXPECT_DOUBLE_EQ(info.mean, sum / static_cast<double>(distances.size()));
    EXPECT_EQ(info.max, *std::max_element(distances.begin(), distances.end()));
    distances.clear();
  });
  trainer.train();
  EXPECT_GT(updates_with_episodes, 0);
}

TEST(Trainer, KlEarlyStopCutsTheEpochs) {
  ppo::Config config = tiny_config();
  config.update_epochs = 8;
  config.learning_rate = 1e-2;
  config.target_kl = 1e-9;
  ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
  std::vector<std::int64_t> epochs;
  trainer.set_update_callback([&](const ppo::UpdateStats& s) { epochs.push_back(s.epochs_run); });
  trainer.train_until(2);
  ASSERT_EQ(epochs.size(), 2u);
  for (std::int64_t e : epochs) EXPECT_EQ(e, 1);
}

namespace {

// Pendulum whose rewards turn NaN: training must stop with a Diverged report.
class NanRewardPendulum final : public ppo::Env {
 public:
  const ppo::Box& observation_space() const override { return inner_.observation_space(); }
  const ppo::Box& action_space() const override { return inner_.action_space(); }
  void reset(std::uint64_t seed, std::vector<float>& observation) override {
    inner_.reset(seed, observation);
  }
  void step(const std::vector<float>& action, ppo::StepResult& result) override {
    inner_.step(action, result);
    result.reward = std::nan("");
  }

 private:
  ppo::Pendulum inner_;
};

}  // namespace

TEST(Trainer, NanLossIsReportedAsDivergedWithTheIteration) {
  ppo::Config config = tiny_config();
  config.normalize_reward = false;
  ppo::Trainer trainer(config, [] { return std::make_unique<NanRewardPendulum>(); });
  try {
    trainer.train();
    FAIL() << "expected ppo::Diverged";
  } catch (const ppo::Diverged& e) {
    EXPECT_EQ(e.iteration, 1);
    EXPECT_TRUE(std::isnan(e.loss));
    EXPECT_THAT(e.what(), testing::HasSubstr("iteration 1"));
  }
}

TEST(Trainer, TrajectoryHookMustBeSetBeforeTrainingStarts) {
  const ppo::Config config = tiny_config();
  ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
  trainer.train_until(1);
  EXPECT_THROW(trainer.set_trajectory_hook([](const ppo::Trajectory&) {}), std::logic_error);
}
