#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "eval/evaluation_comparison.hpp"

namespace {

using testing::HasSubstr;

// An evaluation of the named policies on `seeds`; successes[p][i] is policy p's outcome on
// seeds[i], and every episode of policy p reports `spills` food_spilled.
eval::EvalReport evaluation(const std::vector<std::uint64_t>& seeds,
                            const std::vector<std::string>& names,
                            const std::vector<std::vector<bool>>& successes,
                            const std::vector<double>& spills) {
  eval::EvalReport report;
  report.seeds = seeds;
  report.policy_names = names;
  for (std::size_t p = 0; p < names.size(); ++p) {
    std::vector<eval::EpisodeMetrics> episodes(seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      episodes[i].seed = seeds[i];
      episodes[i].success = successes[p][i];
      episodes[i].length = 100;
      episodes[i].mean_force_on_human = 1.0 + static_cast<double>(p);
      episodes[i].task_counters["food_spilled"] = spills[p];
    }
    report.episodes.push_back(episodes);
  }
  return report;
}

std::vector<bool> flags(const std::string& pattern) {
  std::vector<bool> out;
  for (char c : pattern) out.push_back(c == '1');
  return out;
}

const std::vector<std::uint64_t> kTenSeeds = {10, 11, 12, 13, 14, 15, 16, 17, 18, 19};

TEST(EvaluationComparison, CountsTheDiscordantSeedsOfEachPolicy) {
  const eval::EvalReport first = evaluation(kTenSeeds, {"PPO", "Diffusion"},
                                            {flags("1111000000"), flags("1100000000")}, {0.0, 1.0});
  const eval::EvalReport second = evaluation(
      kTenSeeds, {"PPO", "Diffusion"}, {flags("1111000000"), flags("0011111111")}, {0.0, 0.5});
  const eval::EvaluationComparison comparison =
      eval::compare_evaluations(first, "runs/a", second, "runs/b", {}, {});
  ASSERT_EQ(comparison.policies.size(), 2u);
  EXPECT_EQ(comparison.shared_seeds, 10u);
  EXPECT_EQ(comparison.first_only_seeds, 0u);
  const eval::PolicyChange& ppo = comparison.policies[0];
  EXPECT_EQ(ppo.policy, "PPO");
  EXPECT_EQ(ppo.test.only_first + ppo.test.only_second, 0);
  EXPECT_DOUBLE_EQ(ppo.test.p_value, 1.0);
  const eval::PolicyChange& diffusion = comparison.policies[1];
  EXPECT_EQ(diffusion.first.successes, 2);
  EXPECT_EQ(diffusion.second.successes, 8);
  EXPECT_EQ(diffusion.test.only_first, 2);
  EXPECT_EQ(diffusion.test.only_second, 8);
  EXPECT_DOUBLE_EQ(diffusion.test.p_value, eval::mcnemar_exact(2, 8).p_value);
  EXPECT_DOUBLE_EQ(diffusion.second.mean_task_counters.at("food_spilled"), 0.5);
}

TEST(EvaluationComparison, PairsOnlyTheSharedSeedsInTheFirstOrder) {
  // Seed 3 succeeds in the first evaluation only, seed 4 in the second only.
  const eval::EvalReport first = evaluation({1, 2, 3, 4}, {"Diffusion"}, {flags("1110")}, {0.0});
  const eval::EvalReport second = evaluation({4, 3, 9}, {"Diffusion"}, {flags("101")}, {0.0});
  const eval::EvaluationComparison comparison =
      eval::compare_evaluations(first, "a", second, "b", {"Diffusion"}, {});
  EXPECT_EQ(comparison.shared_seeds, 2u);
  EXPECT_EQ(comparison.first_only_seeds, 2u);
  EXPECT_EQ(comparison.second_only_seeds, 1u);
  const eval::PolicyChange& change = comparison.policies[0];
  EXPECT_EQ(change.first.episodes, 2);
  EXPECT_EQ(change.first.successes, 1);
  EXPECT_EQ(change.second.successes, 1);
  EXPECT_EQ(change.test.only_first, 1);   // seed 3
  EXPECT_EQ(change.test.only_second, 1);  // seed 4
  EXPECT_THAT(eval::comparison_markdown(comparison),
              HasSubstr("Left out: 2 seeds only the first evaluated, 1 only the second."));
}

TEST(EvaluationComparison, DefaultsToThePoliciesBothHaveInTheFirstOrder) {
  const eval::EvalReport first = evaluation(kTenSeeds, {"MLP BC", "PPO", "Diffusion"},
                                            {flags("1"), flags("1"), flags("1")}, {0, 0, 0});
  const eval::EvalReport second =
      evaluation(kTenSeeds, {"Diffusion", "MLP BC"}, {flags("0"), flags("0")}, {0, 0});
  const eval::EvaluationComparison comparison =
      eval::compare_evaluations(first, "a", second, "b", {}, {});
  ASSERT_EQ(comparison.policies.size(), 2u);
  EXPECT_EQ(comparison.policies[0].policy, "MLP BC");
  EXPECT_EQ(comparison.policies[1].policy, "Diffusion");
}

TEST(EvaluationComparison, RejectsWhatCannotBePaired) {
  const eval::EvalReport first = evaluation({1, 2}, {"PPO"}, {flags("10")}, {0});
  const eval::EvalReport other_policy = evaluation({1, 2}, {"Diffusion"}, {flags("10")}, {0});
  const eval::EvalReport other_seeds = evaluation({7, 8}, {"PPO"}, {flags("10")}, {0});
  const auto message = [](const std::function<void()>& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message([&] {
                eval::compare_evaluations(first, "runs/a", first, "runs/b", {"Diffusion"}, {});
              }),
              HasSubstr("runs/a: no policy \"Diffusion\" (it has PPO)"));
  EXPECT_THAT(
      message([&] { eval::compare_evaluations(first, "runs/a", other_policy, "runs/b", {}, {}); }),
      HasSubstr("no policy in common: runs/a has PPO; runs/b has Diffusion"));
  EXPECT_THAT(
      message([&] { eval::compare_evaluations(first, "runs/a", other_seeds, "runs/b", {}, {}); }),
      HasSubstr("runs/a and runs/b share no episode seed"));
}

TEST(EvaluationComparison, MarkdownAndJsonCarryTheTestAndTheRisk) {
  const eval::EvalReport first = evaluation(kTenSeeds, {"Diffusion"}, {flags("1100000000")}, {1.0});
  const eval::EvalReport second =
      evaluation(kTenSeeds, {"Diffusion"}, {flags("0011111111")}, {0.5});
  const eval::EvaluationComparison comparison =
      eval::compare_evaluations(first, "runs/a", second, "runs/b", {}, {});
  const std::string md = eval::comparison_markdown(comparison);
  EXPECT_THAT(md, HasSubstr("Paired on 10 shared episode seeds. First: runs/a; second: runs/b."));
  EXPECT_THAT(md, HasSubstr("| Diffusion | 20.0 % (2/10) [5.7, 51.0] % | 80.0 % (8/10) "));
  EXPECT_THAT(md, HasSubstr(" | +60.0 points | 2 | 8 | 0.1094 |"));
  EXPECT_THAT(md, HasSubstr("| food_spilled |"));
  EXPECT_THAT(md, HasSubstr("| 1.00 -> 0.50 |"));
  const nlohmann::json json = nlohmann::json::parse(eval::comparison_json(comparison));
  EXPECT_EQ(json.at("shared_seeds"), 10);
  EXPECT_EQ(json.at("policies").at(0).at("second").at("successes"), 8);
  EXPECT_EQ(json.at("policies").at(0).at("first_only_successes"), 2);
  EXPECT_DOUBLE_EQ(json.at("policies").at(0).at("p_value").get<double>(),
                   comparison.policies[0].test.p_value);
}

}  // namespace
