#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "ppo/policy.hpp"

namespace {

ppo::Policy trained_looking_policy() {
  ppo::Config config;
  config.actor_hidden = {8};
  config.critic_hidden = {8};
  ppo::Policy policy(config, 3, 1);
  const float observations[] = {1.0f, 0.0f, 2.0f, 0.5f, -0.5f, -3.0f};
  policy.observation_normalizer().update(observations, 2);
  return policy;
}

}  // namespace

TEST(Policy, DeterministicModeGivesTheMeanAndStochasticIsSeeded) {
  ppo::Policy policy = trained_looking_policy();
  const float obs[] = {0.3f, -0.2f, 1.0f};
  nn_core::Generator g1(5), g2(5);
  std::vector<float> mean1, mean2, sample1, sample2;
  policy.act(obs, 1, ppo::ActionMode::kDeterministic, g1, mean1);
  policy.act(obs, 1, ppo::ActionMode::kDeterministic, g1, mean2);
  EXPECT_EQ(mean1, mean2);
  policy.act(obs, 1, ppo::ActionMode::kStochastic, g1, sample1);
  policy.act(obs, 1, ppo::ActionMode::kStochastic, g2, sample2);
  EXPECT_EQ(sample1, sample2);  // same generator seed, and deterministic calls drew nothing
  EXPECT_NE(sample1, mean1);
}

TEST(Policy, SaveAndLoadRoundTripExactly) {
  ppo::Policy policy = trained_looking_policy();
  const std::string path = testing::TempDir() + "ppo_policy_roundtrip.safetensors";
  policy.save(path);
  ppo::Policy loaded = ppo::Policy::load(path);
  EXPECT_EQ(ppo::to_yaml(loaded.config()), ppo::to_yaml(policy.config()));
  EXPECT_EQ(loaded.observation_normalizer().stats().mean(),
            policy.observation_normalizer().stats().mean());
  EXPECT_EQ(loaded.observation_normalizer().stats().var(),
            policy.observation_normalizer().stats().var());
  EXPECT_EQ(loaded.observation_normalizer().stats().count(),
            policy.observation_normalizer().stats().count());
  const float obs[] = {0.3f, -0.2f, 1.0f, 2.0f, 1.0f, -4.0f};
  nn_core::Generator g(1);
  std::vector<float> a, b;
  policy.act(obs, 2, ppo::ActionMode::kDeterministic, g, a);
  loaded.act(obs, 2, ppo::ActionMode::kDeterministic, g, b);
  EXPECT_EQ(a, b);
}

TEST(Policy, LoadingAFileWithoutAPolicyNamesTheFile) {
  const std::string path = testing::TempDir() + "ppo_not_a_policy.safetensors";
  std::ofstream(path) << "garbage";
  EXPECT_THAT([&] { ppo::Policy::load(path); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr(path)));
}
