#include <gtest/gtest.h>

#include "ppo/evaluate.hpp"
#include "ppo/point_reach.hpp"

namespace {

ppo::Policy small_policy() {
  ppo::Config config;
  config.actor_hidden = {8};
  config.critic_hidden = {8};
  config.log_std_init = -1.0;
  return ppo::Policy(config, 4, 2);
}

ppo::EnvFactory point_reach() {
  return [] { return std::make_unique<ppo::PointReach>(); };
}

}  // namespace

TEST(Evaluate, EpisodesDoNotDependOnBatchingInEitherMode) {
  ppo::Policy policy = small_policy();
  for (const ppo::ActionMode mode :
       {ppo::ActionMode::kDeterministic, ppo::ActionMode::kStochastic}) {
    ppo::EvalRequest request;
    request.seeds = ppo::seed_range(100, 9);
    request.mode = mode;
    request.sampling_seed = 3;
    request.num_envs = 1;
    const ppo::EvalReport one = ppo::evaluate(policy, point_reach(), request);
    request.num_envs = 4;
    request.num_threads = 2;
    const ppo::EvalReport four = ppo::evaluate(policy, point_reach(), request);
    ASSERT_EQ(one.episodes.size(), 9u);
    for (std::size_t i = 0; i < 9; ++i) {
      EXPECT_EQ(one.episodes[i].seed, 100 + i);
      EXPECT_EQ(one.episodes[i].episode_return, four.episodes[i].episode_return);
      EXPECT_EQ(one.episodes[i].length, four.episodes[i].length);
    }
  }
}

TEST(Evaluate, MatchesAManualDeterministicRolloutAndFeedsTheHook) {
  ppo::Policy policy = small_policy();
  ppo::EvalRequest request;
  request.seeds = {42, 43};
  std::vector<ppo::Trajectory> seen;
  const ppo::EvalReport report = ppo::evaluate(
      policy, point_reach(), request, [&](const ppo::Trajectory& t) { seen.push_back(t); });
  ASSERT_EQ(seen.size(), 2u);

  ppo::PointReach env;
  std::vector<float> obs, action, clipped;
  ppo::StepResult result;
  nn_core::Generator unused(0);
  env.reset(42, obs);
  double total = 0.0;
  std::size_t length = 0;
  do {
    policy.act(obs.data(), 1, ppo::ActionMode::kDeterministic, unused, action);
    ppo::step_clipped(env, action.data(), clipped, result);
    total += result.reward;
    obs = result.observation;
    ++length;
  } while (!result.terminated && !result.truncated);
  EXPECT_DOUBLE_EQ(report.episodes[0].episode_return, total);
  EXPECT_EQ(report.episodes[0].length, length);
  const ppo::Trajectory& first = seen[0].seed == 42 ? seen[0] : seen[1];
  EXPECT_EQ(first.length(), length);
  EXPECT_EQ(first.observations.size(), length * 4);
  EXPECT_EQ(first.final_observation, obs);
  EXPECT_TRUE(first.has_success);
  EXPECT_EQ(report.success_rate(), (report.episodes[0].success + report.episodes[1].success) / 2.0);
}
