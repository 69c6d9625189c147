#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "ppo/config.hpp"

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(Config, DefaultsAreValidAndFollowCleanRl) {
  const ppo::Config config;
  EXPECT_NO_THROW(config.validate());
  EXPECT_EQ(config.minibatch_size(), 64);
  EXPECT_EQ(config.num_iterations(), 488);
  EXPECT_EQ(config.activation, ppo::Activation::kRelu);
}

TEST(Config, LoadsFieldsAndKeepsTheRestAtDefaults) {
  const std::string path = write_temp("ppo_config_ok.yaml",
                                      "num_envs: 4\nnum_steps: 1024\nlearning_rate: 1.0e-3\n"
                                      "activation: tanh\nactor_hidden: [32, 16]\n"
                                      "target_kl: 0.02\nanneal_lr: false\n");
  const ppo::Config config = ppo::load_config(path);
  EXPECT_EQ(config.num_envs, 4);
  EXPECT_EQ(config.num_steps, 1024);
  EXPECT_DOUBLE_EQ(config.learning_rate, 1e-3);
  EXPECT_EQ(config.activation, ppo::Activation::kTanh);
  EXPECT_EQ(config.actor_hidden, (std::vector<std::int64_t>{32, 16}));
  EXPECT_DOUBLE_EQ(config.target_kl.value(), 0.02);
  EXPECT_FALSE(config.anneal_lr);
  EXPECT_DOUBLE_EQ(config.gamma, 0.99);
}

TEST(Config, YamlRoundTripGivesAnEqualConfig) {
  ppo::Config config;
  config.seed = 18446744073709551615ULL;
  config.learning_rate = 0.000123456789;
  config.target_kl = 0.015;
  config.critic_hidden = {7, 9, 11};
  config.clip_vloss = false;
  const ppo::Config back = ppo::load_config(write_temp("ppo_config_rt.yaml", ppo::to_yaml(config)));
  EXPECT_EQ(ppo::to_yaml(back), ppo::to_yaml(config));
  EXPECT_EQ(back.seed, config.seed);
  EXPECT_EQ(back.learning_rate, config.learning_rate);
  EXPECT_EQ(back.critic_hidden, config.critic_hidden);
}

TEST(Config, ReadsANamedSection) {
  const std::string path = write_temp("ppo_config_section.yaml",
                                      "ppo:\n  num_steps: 512\n"
                                      "other:\n  x: 1\n");
  EXPECT_EQ(ppo::load_config(path, "ppo").num_steps, 512);
  EXPECT_THAT([&] { ppo::load_config(path, "missing"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("missing top-level section")));
}

TEST(Config, ErrorsNameTheFileAndTheField) {
  const std::string bad_value = write_temp("ppo_bad_value.yaml", "ppo:\n  num_steps: -5\n");
  EXPECT_THAT([&] { ppo::load_config(bad_value, "ppo"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("config " + bad_value + ": ppo.num_steps must be > 0 (got -5)")));
  const std::string unknown = write_temp("ppo_unknown.yaml", "learning_rat: 0.1\n");
  EXPECT_THAT([&] { ppo::load_config(unknown); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown field learning_rat")));
  const std::string wrong_type = write_temp("ppo_wrong_type.yaml", "gamma: fast\n");
  EXPECT_THAT([&] { ppo::load_config(wrong_type); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("gamma has the wrong type")));
  const std::string activation = write_temp("ppo_activation.yaml", "activation: gelu\n");
  EXPECT_THAT([&] { ppo::load_config(activation); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("activation must be relu or tanh")));
  const std::string divisor = write_temp("ppo_divisor.yaml", "num_minibatches: 30\n");
  EXPECT_THAT([&] { ppo::load_config(divisor); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("num_minibatches must be a divisor")));
  EXPECT_THAT([] { ppo::load_config("/nonexistent/ppo.yaml"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cannot open")));
}

TEST(Config, HelpListsEveryField) {
  const auto help = ppo::config_field_help();
  EXPECT_EQ(help.size(), 29u);
  EXPECT_EQ(help.front().first, "env");
}

TEST(Config, ShippedPresetsLoad) {
  for (const char* name : {"pendulum.yaml", "point_reach.yaml", "assistive_gym_rllib.yaml"})
    EXPECT_NO_THROW(ppo::load_config(std::string(PPO_CONFIG_DIR) + "/" + name)) << name;
  const ppo::Config rllib =
      ppo::load_config(std::string(PPO_CONFIG_DIR) + "/assistive_gym_rllib.yaml");
  EXPECT_EQ(rllib.batch_size(), 19200);
  EXPECT_EQ(rllib.minibatch_size(), 128);
}
