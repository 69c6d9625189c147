#include <gtest/gtest.h>

#include <nn_core/generator.hpp>
#include <vector>

#include "ppo/pendulum.hpp"
#include "ppo/point_reach.hpp"
#include "ppo/vector_env.hpp"

namespace {

ppo::EnvFactory pendulum_factory() {
  return [] { return std::make_unique<ppo::Pendulum>(); };
}

std::vector<float> random_actions(nn_core::Generator& random, std::size_t n) {
  std::vector<float> actions(n);
  for (auto& a : actions) a = static_cast<float>(-3.0 + 6.0 * random.uniform_double());
  return actions;
}

// Observations after `steps` random steps, concatenated.
std::vector<float> run(std::size_t num_threads, int steps) {
  ppo::VectorEnv envs(pendulum_factory(), 5, 123, num_threads);
  envs.reset();
  nn_core::Generator random(9);
  std::vector<float> trace;
  for (int t = 0; t < steps; ++t) {
    envs.step(random_actions(random, 5));
    trace.insert(trace.end(), envs.observations().begin(), envs.observations().end());
  }
  return trace;
}

}  // namespace

TEST(VectorEnv, ResultsDoNotDependOnTheThreadCount) {
  EXPECT_EQ(run(1, 450), run(3, 450));
}

TEST(VectorEnv, AutoResetsIntoTheNextSeededEpisodeAndKeepsTheFinalObservation) {
  ppo::VectorEnv envs(pendulum_factory(), 2, 77);
  envs.reset();
  std::vector<float> zeros(2, 0.0f);
  for (int t = 0; t < 199; ++t) {
    envs.step(zeros);
    ASSERT_TRUE(envs.finished_episodes().empty());
  }
  envs.step(zeros);
  ASSERT_EQ(envs.finished_episodes().size(), 2u);
  for (std::size_t e = 0; e < 2; ++e) {
    const ppo::Trajectory& episode = envs.finished_episodes()[e];
    EXPECT_EQ(episode.env_index, e);
    EXPECT_EQ(episode.seed, ppo::episode_seed(77, e, 0));
    EXPECT_EQ(episode.length(), 200u);
    EXPECT_TRUE(episode.truncated);
    EXPECT_EQ(episode.final_observation, envs.last_result(e).observation);
    ppo::Pendulum fresh;
    std::vector<float> first;
    fresh.reset(ppo::episode_seed(77, e, 1), first);
    EXPECT_EQ(envs.current_seed(e), ppo::episode_seed(77, e, 1));
    EXPECT_TRUE(std::equal(first.begin(), first.end(), envs.observations().begin() + 3 * e));
  }
}

TEST(VectorEnv, HookReceivesEpisodesThatReplayFromTheirSeed) {
  ppo::VectorEnv envs([] { return std::make_unique<ppo::PointReach>(); }, 3, 5);
  std::vector<ppo::Trajectory> seen;
  envs.set_trajectory_hook([&](const ppo::Trajectory& t) { seen.push_back(t); });
  envs.reset();
  nn_core::Generator random(1);
  for (int t = 0; t < 120; ++t) envs.step(random_actions(random, 6));
  ASSERT_GE(seen.size(), 6u);
  for (const auto& episode : seen) {
    ASSERT_EQ(episode.observations.size(), episode.length() * 4);
    ASSERT_EQ(episode.actions.size(), episode.length() * 2);
    for (float a : episode.actions) ASSERT_LE(std::abs(a), 1.0f);  // clipped
    ppo::PointReach env;
    std::vector<float> obs;
    env.reset(episode.seed, obs);
    ppo::StepResult result;
    for (std::size_t t = 0; t < episode.length(); ++t) {
      ASSERT_TRUE(std::equal(obs.begin(), obs.end(), episode.observations.begin() + 4 * t));
      env.step({episode.actions[2 * t], episode.actions[2 * t + 1]}, result);
      ASSERT_FLOAT_EQ(episode.rewards[t], static_cast<float>(result.reward));
      obs = result.observation;
    }
    EXPECT_EQ(obs, episode.final_observation);
    EXPECT_TRUE(episode.has_success);
    EXPECT_EQ(episode.success, episode.terminated);
  }
}

TEST(VectorEnv, RestoredStateContinuesExactly) {
  ppo::VectorEnv original(pendulum_factory(), 3, 31);
  original.reset();
  nn_core::Generator random(4);
  for (int t = 0; t < 250; ++t) original.step(random_actions(random, 3));
  const ppo::VectorEnv::State saved = original.state();
  nn_core::Generator random_copy = random;

  ppo::VectorEnv restored(pendulum_factory(), 3, 31);
  restored.restore(saved);
  EXPECT_EQ(restored.observations(), original.observations());
  for (int t = 0; t < 300; ++t) {
    const std::vector<float> actions = random_actions(random, 3);
    ASSERT_EQ(actions, random_actions(random_copy, 3));
    original.step(actions);
    restored.step(actions);
    ASSERT_EQ(restored.observations(), original.observations()) << "step " << t;
  }
}

TEST(VectorEnv, RejectsWrongActionCount) {
  ppo::VectorEnv envs(pendulum_factory(), 2, 1);
  envs.reset();
  EXPECT_THROW(envs.step(std::vector<float>(3)), std::invalid_argument);
  EXPECT_THROW(ppo::VectorEnv(pendulum_factory(), 0, 1), std::invalid_argument);
}
