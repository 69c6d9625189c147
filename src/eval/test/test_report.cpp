#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "eval/report.hpp"
#include "toy_environment.hpp"

namespace {

eval::Report toy_report() {
  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(0, 50);
  const eval::EvalReport evaluation = eval::evaluate(
      [] { return std::make_unique<eval::test::ReachEnvironment>(); },
      {{"PPO", [] { return std::make_unique<eval::test::NoisyProportionalPolicy>(0.5, 3.0); }},
       {"Diffusion",
        [] { return std::make_unique<eval::test::NoisyProportionalPolicy>(0.5, 0.0); }}},
      request);
  eval::Report report;
  report.title = "Toy";
  report.tasks.push_back(eval::task_result("reach", evaluation, {{"PPO", "Diffusion"}}, {}));
  report.tasks.back().reference = "33 % -> 86 %";
  report.notes.push_back("50 seeds");
  return report;
}

TEST(Report, MarkdownHasTheShapeOfTable1) {
  const eval::Report report = toy_report();
  const std::string md = eval::report_markdown(report);
  EXPECT_THAT(md, testing::HasSubstr("| Task | PPO success | Diffusion success | 95 % Wilson "
                                     "intervals | McNemar p (PPO vs Diffusion) | Paper |"));
  EXPECT_THAT(md, testing::HasSubstr("| reach | "));
  EXPECT_THAT(md, testing::HasSubstr("100.0 % (50/50)"));
  EXPECT_THAT(md, testing::HasSubstr("overshoots"));
  EXPECT_THAT(md, testing::HasSubstr("- 50 seeds"));
}

TEST(Report, JsonCarriesTheSummariesAndTheTest) {
  const eval::Report report = toy_report();
  const nlohmann::json json = nlohmann::json::parse(eval::report_json(report));
  const nlohmann::json& task = json.at("tasks").at(0);
  EXPECT_EQ(task.at("task"), "reach");
  EXPECT_EQ(task.at("policies").at(1).at("successes"), 50);
  const eval::PairedComparison& comparison = report.tasks[0].comparisons[0];
  EXPECT_EQ(task.at("comparisons").at(0).at("p_value").get<double>(), comparison.test.p_value);
  EXPECT_EQ(task.at("comparisons").at(0).at("candidate_only_successes"),
            comparison.test.only_second);
  EXPECT_LT(comparison.test.p_value, 0.05);
  EXPECT_GT(comparison.test.only_second, comparison.test.only_first);
}

TEST(Report, SummaryAggregatesMatchTheEpisodes) {
  std::vector<eval::EpisodeMetrics> episodes(4);
  for (int i = 0; i < 4; ++i) {
    episodes[i].success = i < 3;
    episodes[i].steps_to_success = i < 3 ? 10 * (i + 1) : -1;
    episodes[i].episode_return = i;
    episodes[i].length = 100;
    episodes[i].max_force_on_human = 2.0 * i;
    episodes[i].task_counters["spilled"] = i;
  }
  const eval::PolicySummary s = eval::summarize("p", episodes, {});
  EXPECT_EQ(s.successes, 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_DOUBLE_EQ(s.mean_return, 1.5);
  EXPECT_DOUBLE_EQ(s.mean_steps_to_success, 20.0);
  EXPECT_DOUBLE_EQ(s.mean_max_force_on_human, 3.0);
  EXPECT_DOUBLE_EQ(s.mean_task_counters.at("spilled"), 1.5);
  EXPECT_DOUBLE_EQ(s.success_interval.lower, eval::wilson_interval(3, 4).lower);
}

}  // namespace

TEST(Report, FiguresBecomeAnEpisodesSectionAndJsonEntries) {
  eval::Report report = toy_report();
  EXPECT_THAT(eval::report_markdown(report), testing::Not(testing::HasSubstr("## Episodes")));
  report.figures.push_back({"Diffusion, episode 3: success", "sheets/diffusion_episode_3.png"});
  const std::string md = eval::report_markdown(report);
  EXPECT_THAT(md, testing::HasSubstr("## Episodes"));
  EXPECT_THAT(md, testing::HasSubstr(
                      "![Diffusion, episode 3: success](sheets/diffusion_episode_3.png)"));
  const nlohmann::json json = nlohmann::json::parse(eval::report_json(report));
  EXPECT_EQ(json.at("figures").at(0).at("path"), "sheets/diffusion_episode_3.png");
}
