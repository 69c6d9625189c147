#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/episodes_csv.hpp"
#include "toy_environment.hpp"

namespace {

eval::EvalReport toy_report() {
  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(5, 6);
  return eval::evaluate(
      [] { return std::make_unique<eval::test::ReachEnvironment>(); },
      {{"PPO stochastic",
        [] { return std::make_unique<eval::test::NoisyProportionalPolicy>(0.5, 1.0); }},
       {"Diffusion",
        [] { return std::make_unique<eval::test::NoisyProportionalPolicy>(0.5, 0.0); }}},
      request);
}

TEST(EpisodesCsv, RoundTripsEveryField) {
  const eval::EvalReport original = toy_report();
  const eval::EvalReport parsed = eval::parse_episodes_csv(eval::episodes_csv(original), "e.csv");
  EXPECT_EQ(parsed.seeds, original.seeds);
  EXPECT_EQ(parsed.policy_names, original.policy_names);
  for (std::size_t p = 0; p < original.episodes.size(); ++p) {
    for (std::size_t i = 0; i < original.seeds.size(); ++i) {
      const eval::EpisodeMetrics& a = original.episodes[p][i];
      const eval::EpisodeMetrics& b = parsed.episodes[p][i];
      EXPECT_EQ(a.seed, b.seed);
      EXPECT_EQ(a.success, b.success);
      EXPECT_EQ(a.episode_return, b.episode_return);
      EXPECT_EQ(a.length, b.length);
      EXPECT_EQ(a.steps_to_success, b.steps_to_success);
      EXPECT_EQ(a.max_force_on_human, b.max_force_on_human);
      EXPECT_EQ(a.mean_force_on_human, b.mean_force_on_human);
      EXPECT_EQ(a.steps_force_above_limit, b.steps_force_above_limit);
      EXPECT_EQ(a.task_counters, b.task_counters);
    }
  }
}

TEST(EpisodesCsv, NamesTheFileLineAndColumnOfABadValue) {
  std::string csv = eval::episodes_csv(toy_report());
  const std::size_t second_line = csv.find('\n') + 1;
  const std::size_t seed_start = csv.find(',', second_line) + 1;
  csv.replace(seed_start, csv.find(',', seed_start) - seed_start, "abc");
  EXPECT_THAT([&] { eval::parse_episodes_csv(csv, "runs/x/eval/episodes.csv"); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(testing::HasSubstr("runs/x/eval/episodes.csv: line 2"),
                                 testing::HasSubstr("'seed'"), testing::HasSubstr("abc"))));
}

TEST(EpisodesCsv, RejectsAWrongHeaderAndUnpairedPolicies) {
  EXPECT_THAT([] { eval::parse_episodes_csv("name,seed\n", "e.csv"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("line 1")));
  std::string csv = eval::episodes_csv(toy_report());
  csv = csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1);  // drop Diffusion's last episode
  EXPECT_THAT([&] { eval::parse_episodes_csv(csv, "e.csv"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("same seeds")));
}

}  // namespace
