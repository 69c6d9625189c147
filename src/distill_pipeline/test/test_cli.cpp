#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "distill_pipeline/cli.hpp"
#include "distill_pipeline/pipeline_config.hpp"
#include "distill_pipeline/run_directory.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episodes_csv.hpp"

namespace {

const std::string kConfigDir = DISTILL_PIPELINE_SOURCE_CONFIG_DIR;

struct Outcome {
  int status;
  std::string out;
  std::string err;
};

Outcome cli(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "distill_pipeline");
  std::vector<const char*> argv;
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status =
      distill_pipeline::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

std::filesystem::path scratch(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dp_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

TEST(Cli, HelpDescribesTheCommandsAndTheirOptions) {
  Outcome help = cli({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::AllOf(testing::HasSubstr("run"), testing::HasSubstr("report"),
                                       testing::HasSubstr("compare"),
                                       testing::HasSubstr("quick preset on Feeding")));
  help = cli({"run", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::AllOf(testing::HasSubstr("--preset"), testing::HasSubstr("--seed"),
                                       testing::HasSubstr("--overwrite")));
  help = cli({"report", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::HasSubstr("run_dir"));
  help = cli({"trace", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out,
              testing::AllOf(testing::HasSubstr("run_dir"), testing::HasSubstr("--policy"),
                             testing::HasSubstr("--seed"), testing::HasSubstr("JSON line")));
  help = cli({"compare", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out,
              testing::AllOf(testing::HasSubstr("run_dirs"), testing::HasSubstr("--policy"),
                             testing::HasSubstr("--json")));
}

TEST(Cli, BadInputPrintsAnErrorAndExitsWithStatusTwo) {
  const auto out = scratch("bad_input");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"run", "--task", "cooking", "--out", out.string(), "--config-dir", kConfigDir},
       "error: unknown task 'cooking'"},
      {{"run", "--preset", "huge", "--out", out.string(), "--config-dir", kConfigDir},
       "error: unknown preset 'huge'"},
      {{"run", "--no-such-flag"}, "error: "},
      {{"run", "--seed", "minus"}, "error: "},
      {{"run", "--config", (out / "missing.yaml").string(), "--out", out.string()},
       "cannot open the file"},
      {{"report", out.string()}, "error: run directory " + out.string() + " has no config.yaml"},
      {{"trace", out.string(), "--policy", "Diffusion", "--seed", "1"},
       "error: run directory " + out.string() + " has no config.yaml"},
      {{"trace", out.string(), "--seed", "1"}, "error: --policy is required"},
      {{"dance"}, "error: "}};
  for (const auto& [arguments, message] : cases) {
    const Outcome outcome = cli(arguments);
    EXPECT_EQ(outcome.status, 2) << arguments[0] << " "
                                 << (arguments.size() > 1 ? arguments[1] : "");
    EXPECT_THAT(outcome.err, testing::HasSubstr(message));
  }
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing was created
}

TEST(Cli, MalformedYamlNamesTheFile) {
  const auto dir = scratch("yaml");
  std::filesystem::create_directories(dir);
  const auto config = dir / "mine.yaml";
  std::ofstream(config) << "task: feeding\nppo: [\n";
  const Outcome outcome =
      cli({"run", "--config", config.string(), "--out", (dir / "run").string()});
  EXPECT_EQ(outcome.status, 2);
  EXPECT_THAT(outcome.err, testing::HasSubstr("config " + config.string() + ": not valid YAML"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, RefusesARunDirectoryOfAnotherConfigAndLeavesItIntact) {
  const auto out = scratch("other_config");
  std::filesystem::create_directories(out);
  std::ofstream(out / "config.yaml") << "task: feeding\npreset: someone-else\n";
  const Outcome outcome =
      cli({"run", "--preset", "tiny", "--out", out.string(), "--config-dir", kConfigDir});
  EXPECT_EQ(outcome.status, 2);
  EXPECT_THAT(outcome.err, testing::HasSubstr("different config"));
  std::ifstream in(out / "config.yaml");
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), "task: feeding\npreset: someone-else\n");
  EXPECT_FALSE(std::filesystem::exists(out / "manifest.json"));
  std::filesystem::remove_all(out);
}

// A run directory whose eval stage finished with `successes` of "Diffusion" and "PPO
// stochastic" on seeds 100..109 ('1' a success), written as the eval stage writes it.
void write_evaluated_run(const std::filesystem::path& root, const std::string& diffusion,
                         const std::string& ppo, const std::string& task = "feeding") {
  distill_pipeline::RunDirectory run(root, "task: " + task + "\n", false);
  eval::EvalReport report;
  report.seeds = eval::consecutive_seeds(100, 10);
  report.policy_names = {"PPO stochastic", "Diffusion"};
  for (const std::string& outcomes : {ppo, diffusion}) {
    std::vector<eval::EpisodeMetrics> episodes(report.seeds.size());
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      episodes[i].seed = report.seeds[i];
      episodes[i].success = outcomes[i] == '1';
      episodes[i].length = 50;
    }
    report.episodes.push_back(episodes);
  }
  eval::write_file_atomically(run.path("eval/episodes.csv"), eval::episodes_csv(report));
  run.mark_finished("eval", {"eval/episodes.csv"}, 1.0);
}

TEST(Cli, TraceRefusesAPolicyWhoseStageHasNotFinished) {
  const auto dir = scratch("trace_unfinished");
  const distill_pipeline::PipelineConfig config = distill_pipeline::load_pipeline_config(
      distill_pipeline::preset_path(kConfigDir, "feeding", "tiny"));
  distill_pipeline::RunDirectory(dir, distill_pipeline::to_yaml(config), false);
  for (const auto& [policy, stage] : std::vector<std::pair<std::string, std::string>>{
           {"PPO deterministic", "ppo"}, {"Diffusion", "ddpm"}, {"MLP BC", "bc"}}) {
    const Outcome outcome = cli({"trace", dir.string(), "--policy", policy, "--seed", "3"});
    EXPECT_EQ(outcome.status, 2) << policy;
    EXPECT_THAT(outcome.err,
                testing::HasSubstr("error: " + dir.string() + ": the " + stage +
                                   " stage, which writes \"" + policy + "\", has not finished"));
    EXPECT_EQ(outcome.out, "");
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, ComparePairsTwoRunsOnTheirSharedSeeds) {
  const auto dir = scratch("compare");
  const std::string first = (dir / "first").string();
  const std::string second = (dir / "second").string();
  write_evaluated_run(first, "1100000000", "1111100000");
  write_evaluated_run(second, "0011111111", "1111100000");

  Outcome outcome = cli({"compare", first, second});
  EXPECT_EQ(outcome.status, 0) << outcome.err;
  EXPECT_THAT(outcome.out, testing::HasSubstr("Paired on 10 shared episode seeds. First: " + first +
                                              "; second: " + second + "."));
  EXPECT_THAT(outcome.out, testing::HasSubstr("| PPO stochastic | 50.0 % (5/10)"));
  EXPECT_THAT(outcome.out, testing::HasSubstr("| +60.0 points | 2 | 8 | 0.1094 |"));

  outcome = cli({"compare", first, second, "--policy", "Diffusion", "--json"});
  EXPECT_EQ(outcome.status, 0) << outcome.err;
  const nlohmann::json json = nlohmann::json::parse(outcome.out);
  ASSERT_EQ(json.at("policies").size(), 1u);
  EXPECT_EQ(json.at("policies").at(0).at("policy"), "Diffusion");
  EXPECT_EQ(json.at("policies").at(0).at("second_only_successes"), 8);

  const std::string other_task = (dir / "bed_bathing").string();
  write_evaluated_run(other_task, "0011111111", "1111100000", "bed_bathing");
  const std::string unevaluated = (dir / "unevaluated").string();
  distill_pipeline::RunDirectory(unevaluated, "task: feeding\n", false);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"compare", first, second, "--policy", "MLP BC"},
       "error: " + first + ": no policy \"MLP BC\" (it has PPO stochastic, Diffusion)"},
      {{"compare", first, other_task},
       "error: " + first + " is a feeding run and " + other_task +
           " a bed_bathing run: only runs of one task can be paired"},
      {{"compare", first, unevaluated},
       "error: run directory " + unevaluated + " has no finished eval stage"},
      {{"compare", first, (dir / "missing").string()}, "has no config.yaml"},
      {{"compare", first}, "error: "}};
  for (const auto& [arguments, message] : cases) {
    outcome = cli(arguments);
    EXPECT_EQ(outcome.status, 2) << arguments.back();
    EXPECT_THAT(outcome.err, testing::HasSubstr(message));
    EXPECT_EQ(outcome.out, "");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
