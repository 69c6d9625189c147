// The whole pipeline on the tiny Feeding preset: every stage, the files it leaves, resume.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "distill_pipeline/cli.hpp"
#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "eval/episodes_csv.hpp"
#include "eval/image.hpp"
#include "tiny_run.hpp"

namespace {

namespace files = distill_pipeline::run_files;
using distill_pipeline::testing::read_file;
using distill_pipeline::testing::scratch_dir;
using distill_pipeline::testing::tiny_request;
const std::filesystem::path kConfigDir = DISTILL_PIPELINE_SOURCE_CONFIG_DIR;

// The stored fields of a dataset, for comparing two files by content (HDF5 files carry
// creation times, so equal datasets need not be equal bytes).
std::vector<std::vector<float>> dataset_contents(const std::filesystem::path& path) {
  std::vector<std::vector<float>> fields;
  for (const ppo::Trajectory& t : distill_pipeline::read_trajectory_dataset(path).trajectories) {
    fields.push_back(t.observations);
    fields.push_back(t.actions);
    fields.push_back(t.rewards);
    fields.push_back({static_cast<float>(t.seed), static_cast<float>(t.success)});
  }
  return fields;
}

TEST(PipelineEndToEnd, TinyPresetRunsEveryStageAndLeavesReportAndDatasets) {
  const auto out = scratch_dir("tiny");
  std::ostringstream log;
  distill_pipeline::RunRequest request = tiny_request(out);
  request.log = &log;
  distill_pipeline::run_pipeline(request);

  for (const std::string& stage : distill_pipeline::stage_names()) {
    EXPECT_THAT(log.str(), testing::HasSubstr("[" + stage + "] starting"));
  }
  for (const char* file :
       {files::kPpoPolicy, files::kPpoLog, files::kRollouts, files::kSuccesses, files::kBcPolicy,
        files::kBcLoss, files::kDdpmCheckpoint, files::kEpisodes, files::kReportMarkdown,
        files::kReportJson, "eval/success_rates.svg", "config.yaml", "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  const nlohmann::json manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  ASSERT_EQ(manifest.at("stages").size(), distill_pipeline::stage_names().size());

  const distill_pipeline::TrajectoryDataset rollouts =
      distill_pipeline::read_trajectory_dataset(out / files::kRollouts);
  ASSERT_FALSE(rollouts.trajectories.empty());
  EXPECT_EQ(nlohmann::json::parse(rollouts.env_args).at("env_name"), "feeding");
  const distill_pipeline::TrajectoryDataset successes =
      distill_pipeline::read_trajectory_dataset(out / files::kSuccesses);
  EXPECT_GE(successes.trajectories.size(),
            static_cast<std::size_t>(request.config.filter.min_trajectories));
  for (const ppo::Trajectory& t : successes.trajectories) {
    EXPECT_EQ(t.observations.size(), t.length() * t.obs_dim);
    EXPECT_EQ(t.actions.size(), t.length() * t.act_dim);
  }

  const nlohmann::json report = nlohmann::json::parse(read_file(out / files::kReportJson));
  const nlohmann::json& policies = report.at("tasks").at(0).at("policies");
  ASSERT_EQ(policies.size(), 4u);  // PPO stochastic, deterministic, diffusion, MLP BC
  for (const nlohmann::json& policy : policies) {
    EXPECT_EQ(policy.at("episodes"), request.config.eval.episodes);
  }
  EXPECT_THAT(read_file(out / files::kReportMarkdown), testing::HasSubstr("| Feeding |"));
  EXPECT_THAT(read_file(out / files::kReportMarkdown),
              testing::AllOf(testing::HasSubstr("McNemar p (MLP BC vs Diffusion)"),
                             testing::HasSubstr("McNemar p (PPO stochastic vs MLP BC)"),
                             testing::HasSubstr("McNemar p (PPO deterministic vs MLP BC)")));
  EXPECT_EQ(report.at("tasks").at(0).at("comparisons").size(), 5u);

  // The eval stage recorded a success or a failure of every policy, replayed exactly from their
  // seeds, and the report shows a contact sheet of each with six keyframes.
  EXPECT_THAT(log.str(), testing::Not(testing::HasSubstr("ended differently")));
  const nlohmann::json& figures = report.at("figures");
  EXPECT_GE(figures.size(), 4u);
  for (const char* slug : {"ppo-stochastic", "ppo-deterministic", "diffusion", "mlp-bc"}) {
    EXPECT_THAT(figures.dump(), testing::HasSubstr("sheets/" + std::string(slug) + "_episode_"))
        << slug;
  }
  for (const nlohmann::json& figure : figures) {
    const std::string path = figure.at("path");
    EXPECT_THAT(read_file(out / files::kReportMarkdown), testing::HasSubstr("](" + path + ")"));
    const eval::Image sheet = eval::read_png(out / "eval" / path);
    EXPECT_EQ(sheet.width, 4 + 6 * (320 + 4)) << path;
    const std::string recording =
        "eval/recordings/" + std::filesystem::path(path).stem().string() + ".json";
    EXPECT_TRUE(std::filesystem::is_regular_file(out / recording)) << recording;
  }

  // The report command rebuilds the same report from the run directory alone.
  const std::string before = read_file(out / files::kReportJson);
  const std::string run_dir = out.string();
  const char* argv[] = {"distill_pipeline", "report", run_dir.c_str()};
  std::ostringstream cli_out, cli_err;
  EXPECT_EQ(distill_pipeline::run_cli(3, argv, cli_out, cli_err), 0) << cli_err.str();
  EXPECT_EQ(read_file(out / files::kReportJson), before);
  EXPECT_THAT(cli_out.str(), testing::HasSubstr("| Feeding |"));

  // trace replays an evaluated episode of each policy exactly, one JSON line per step.
  const eval::EvalReport evaluated =
      eval::parse_episodes_csv(read_file(out / files::kEpisodes), "episodes.csv");
  for (std::size_t p = 0; p < evaluated.policy_names.size(); ++p) {
    const eval::EpisodeMetrics& episode = evaluated.episodes[p].back();
    std::ostringstream trace;
    const eval::EpisodeMetrics traced =
        distill_pipeline::trace_episode(out, evaluated.policy_names[p], episode.seed, trace);
    EXPECT_EQ(traced.success, episode.success) << evaluated.policy_names[p];
    EXPECT_EQ(traced.length, episode.length) << evaluated.policy_names[p];
    EXPECT_DOUBLE_EQ(traced.episode_return, episode.episode_return) << evaluated.policy_names[p];
    EXPECT_EQ(traced.task_counters, episode.task_counters) << evaluated.policy_names[p];
    std::istringstream lines(trace.str());
    int step = 0;
    for (std::string line; std::getline(lines, line); ++step) {
      const nlohmann::json json = nlohmann::json::parse(line);
      if (step <= traced.length) {
        EXPECT_EQ(json.at("step"), step);
        if (step > 0) EXPECT_EQ(json.at("action").size(), 7u);
      } else {
        EXPECT_EQ(json.at("summary").at("seed"), episode.seed);
      }
    }
    EXPECT_EQ(step, traced.length + 2);  // the reset, every step, the summary
  }
  EXPECT_THAT([&] { distill_pipeline::trace_episode(out, "PPO", 1, cli_out); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr(
                  "no policy \"PPO\" (it has PPO stochastic, PPO deterministic, Diffusion, "
                  "MLP BC)")));

  // Rerunning the same request skips every stage.
  std::ostringstream second_log;
  request.log = &second_log;
  distill_pipeline::run_pipeline(request);
  EXPECT_THAT(second_log.str(), testing::Not(testing::HasSubstr("starting")));
  std::filesystem::remove_all(out);
}

// The rows of `policy` in an episodes.csv text.
std::string rows_of(const std::string& csv, const std::string& policy) {
  std::istringstream lines(csv);
  std::string rows;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(policy + ",", 0) == 0) rows += line + "\n";
  }
  return rows;
}

TEST(PipelineEndToEnd, ResumingAfterInterruptionsGivesTheUninterruptedResults) {
  const auto reference = scratch_dir("reference");
  distill_pipeline::run_pipeline(tiny_request(reference));

  const auto resumed = scratch_dir("resumed");
  distill_pipeline::RunRequest request = tiny_request(resumed);
  request.interrupt_ppo_after_update = 1;
  EXPECT_THROW(distill_pipeline::run_pipeline(request), distill_pipeline::Interrupted);
  EXPECT_TRUE(std::filesystem::exists(resumed / files::kPpoCheckpoint));
  request.interrupt_ppo_after_update = -1;
  request.interrupt_ddpm_after_epoch = 1;
  EXPECT_THROW(distill_pipeline::run_pipeline(request), distill_pipeline::Interrupted);
  EXPECT_TRUE(std::filesystem::exists(resumed / files::kDdpmCheckpoint));
  request.interrupt_ddpm_after_epoch = -1;
  std::ostringstream log;
  request.log = &log;
  distill_pipeline::run_pipeline(request);
  EXPECT_THAT(log.str(), testing::HasSubstr("[filter] finished earlier; skipped"));

  // PPO resumed from its update checkpoint and the diffusion policy from its epoch checkpoint
  // (weights, EMA, optimiser moments and dropout generators), both exactly: same data, same
  // diffusion checkpoint and loss log, same episodes for every policy.
  EXPECT_EQ(dataset_contents(resumed / files::kSuccesses),
            dataset_contents(reference / files::kSuccesses));
  EXPECT_EQ(read_file(resumed / files::kDdpmCheckpoint),
            read_file(reference / files::kDdpmCheckpoint));
  EXPECT_EQ(read_file(resumed / files::kDdpmLoss), read_file(reference / files::kDdpmLoss));
  EXPECT_EQ(read_file(resumed / files::kBcPolicy), read_file(reference / files::kBcPolicy));
  const std::string resumed_csv = read_file(resumed / files::kEpisodes);
  const std::string reference_csv = read_file(reference / files::kEpisodes);
  for (const char* policy :
       {distill_pipeline::policy_names::kPpoStochastic,
        distill_pipeline::policy_names::kPpoDeterministic,
        distill_pipeline::policy_names::kDiffusion, distill_pipeline::policy_names::kMlpBc}) {
    const std::string rows = rows_of(resumed_csv, policy);
    EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), request.config.eval.episodes) << policy;
    EXPECT_EQ(rows, rows_of(reference_csv, policy)) << policy;
  }
  std::filesystem::remove_all(reference);
  std::filesystem::remove_all(resumed);
}

TEST(PipelineEndToEnd, AnAblationOfTheDdpmSectionReusesPpoAndTheDataOfAnotherRun) {
  const auto base = scratch_dir("reuse_base");
  distill_pipeline::run_pipeline(tiny_request(base));

  const auto ablation = scratch_dir("reuse_ablation");
  distill_pipeline::RunRequest request = tiny_request(ablation);
  request.config.ddpm.epochs += 1;
  request.reuse_from = base;
  std::ostringstream log;
  request.log = &log;
  distill_pipeline::run_pipeline(request);
  for (const char* stage : {"ppo", "collect", "filter", "bc"}) {
    EXPECT_THAT(log.str(), testing::HasSubstr("[" + std::string(stage) + "] reused from"));
  }
  EXPECT_THAT(log.str(), testing::HasSubstr("[ddpm] starting"));
  EXPECT_EQ(read_file(ablation / files::kPpoPolicy), read_file(base / files::kPpoPolicy));
  EXPECT_EQ(read_file(ablation / files::kSuccesses), read_file(base / files::kSuccesses));
  EXPECT_NE(read_file(ablation / files::kDdpmLoss), read_file(base / files::kDdpmLoss));
  EXPECT_TRUE(std::filesystem::exists(ablation / files::kEpisodes));
  // Rerunning the ablation finds every stage finished in its own directory.
  std::ostringstream again;
  request.log = &again;
  distill_pipeline::run_pipeline(request);
  EXPECT_THAT(again.str(), testing::Not(testing::HasSubstr("starting")));

  // Another sampler or sampling temperature is eval's choice only: the trained diffusion policy
  // is reused too.
  const auto resampled = scratch_dir("reuse_resampled");
  distill_pipeline::RunRequest sampled = tiny_request(resampled);
  sampled.config.ddpm.sampler = ddpm_policy::SamplerKind::kDdpm;  // the tiny preset: DDIM-4
  sampled.config.ddpm.inference_steps = sampled.config.ddpm.train_timesteps;
  sampled.config.ddpm_noise_scale = 0.5f;
  sampled.reuse_from = base;
  std::ostringstream sampled_log;
  sampled.log = &sampled_log;
  distill_pipeline::run_pipeline(sampled);
  EXPECT_THAT(sampled_log.str(), testing::HasSubstr("[ddpm] reused from"));
  EXPECT_THAT(sampled_log.str(), testing::HasSubstr("[eval] starting"));
  EXPECT_EQ(read_file(resampled / files::kDdpmCheckpoint),
            read_file(base / files::kDdpmCheckpoint));

  // The baseline's section is read by bc and eval only: the diffusion policy is reused.
  const auto rebaselined = scratch_dir("reuse_rebaselined");
  distill_pipeline::RunRequest baseline = tiny_request(rebaselined);
  ASSERT_TRUE(baseline.config.bc.has_value());
  baseline.config.bc->epochs += 1;
  baseline.reuse_from = base;
  std::ostringstream baseline_log;
  baseline.log = &baseline_log;
  distill_pipeline::run_pipeline(baseline);
  for (const char* stage : {"ppo", "collect", "filter", "ddpm"}) {
    EXPECT_THAT(baseline_log.str(), testing::HasSubstr("[" + std::string(stage) + "] reused from"));
  }
  for (const char* stage : {"bc", "eval"}) {
    EXPECT_THAT(baseline_log.str(), testing::HasSubstr("[" + std::string(stage) + "] starting"));
  }
  EXPECT_EQ(read_file(rebaselined / files::kDdpmCheckpoint),
            read_file(base / files::kDdpmCheckpoint));
  EXPECT_NE(read_file(rebaselined / files::kBcLoss), read_file(base / files::kBcLoss));

  // Another seed changes PPO's inputs: nothing is reused.
  const auto reseeded = scratch_dir("reuse_reseeded");
  distill_pipeline::RunRequest other = tiny_request(reseeded);
  distill_pipeline::set_seed(other.config, other.config.seed + 1);
  other.reuse_from = base;
  other.stop_after_stage = "ppo";
  std::ostringstream other_log;
  other.log = &other_log;
  distill_pipeline::run_pipeline(other);
  EXPECT_THAT(other_log.str(), testing::Not(testing::HasSubstr("reused")));
  EXPECT_THAT(other_log.str(), testing::HasSubstr("[ppo] starting"));
  for (const auto& dir : {base, ablation, resampled, rebaselined, reseeded})
    std::filesystem::remove_all(dir);
}

TEST(PipelineEndToEnd, CollectStopsOnceTheFiltersMinimumIsOutOfReachAndTheFilterFails) {
  // 200 successes needed, 256 roll-outs allowed: after the first batch of 64 even a success on
  // every roll-out left (192) could not bring them, so collect stops there instead of rolling out
  // the rest, and the filter fails as it would have at the end.
  const auto out = scratch_dir("out_of_reach");
  std::ostringstream log;
  distill_pipeline::RunRequest request = tiny_request(out);
  request.log = &log;
  request.config.collect.target_successes = 200;
  request.config.collect.max_episodes = 256;
  request.config.collect.keep_training_successes = false;
  request.config.filter.max_trajectories = 200;
  request.config.filter.min_trajectories = 200;
  request.config.filter.fill_with_best_returns = false;
  EXPECT_THAT([&] { distill_pipeline::run_pipeline(request); },
              testing::ThrowsMessage<std::runtime_error>(
                  testing::HasSubstr("fewer than filter.min_trajectories = 200")));
  EXPECT_THAT(log.str(), testing::HasSubstr("[collect] stopped early: "));
  EXPECT_THAT(log.str(), testing::HasSubstr("the filter needs"));
  EXPECT_EQ(distill_pipeline::read_trajectory_dataset(out / files::kRollouts).trajectories.size(),
            64u);
  std::filesystem::remove_all(out);
}

TEST(PipelineEndToEnd, AnUnreadableCheckpointIsReportedByNameWithStatusTwo) {
  const auto out = scratch_dir("corrupt");
  distill_pipeline::RunRequest request = tiny_request(out);
  request.interrupt_ppo_after_update = 1;
  EXPECT_THROW(distill_pipeline::run_pipeline(request), distill_pipeline::Interrupted);
  std::ofstream(out / files::kPpoCheckpoint, std::ios::trunc) << "not a checkpoint";
  const std::string out_text = out.string();
  const std::string config_dir = kConfigDir.string();
  const char* argv[] = {"distill_pipeline", "run",          "--preset",        "tiny", "--out",
                        out_text.c_str(),   "--config-dir", config_dir.c_str()};
  std::ostringstream cli_out, cli_err;
  EXPECT_EQ(distill_pipeline::run_cli(8, argv, cli_out, cli_err), 2);
  EXPECT_THAT(cli_err.str(), testing::AllOf(testing::HasSubstr("error: "),
                                            testing::HasSubstr(files::kPpoCheckpoint)));
  std::filesystem::remove_all(out);
}

}  // namespace
