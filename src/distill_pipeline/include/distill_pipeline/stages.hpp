#pragma once
// The stages of the pipeline and the files they write, relative to the run directory.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/run_directory.hpp"
#include "eval/evaluation.hpp"

namespace distill_pipeline {

namespace run_files {
inline constexpr const char* kPpoCheckpoint = "ppo/checkpoint.safetensors";  // resume point
inline constexpr const char* kPpoPolicy = "ppo/policy.safetensors";          // the trained policy
inline constexpr const char* kPpoLog = "ppo/train_log.jsonl";                // one line per update
inline constexpr const char* kTrainingSuccesses = "ppo/training_successes.hdf5";
inline constexpr const char* kRollouts = "data/rollouts.hdf5";    // every collected roll-out
inline constexpr const char* kSuccesses = "data/successes.hdf5";  // D_succ, the ddpm input
inline constexpr const char* kFilterSummary = "data/filter.json";
inline constexpr const char* kBcPolicy = "bc/policy.safetensors";          // the MLP BC baseline
inline constexpr const char* kBcLoss = "bc/loss.csv";                      // epoch,loss
inline constexpr const char* kBcCheckpoint = "bc/checkpoint.safetensors";  // while it trains
inline constexpr const char* kDdpmDir = "ddpm";
inline constexpr const char* kDdpmCheckpoint = "ddpm/checkpoint.safetensors";
inline constexpr const char* kDdpmLoss = "ddpm/loss.csv";
inline constexpr const char* kEpisodes = "eval/episodes.csv";
inline constexpr const char* kReportMarkdown = "eval/report.md";
inline constexpr const char* kReportJson = "eval/report.json";
}  // namespace run_files

/// The policy names of the eval stage and the report.
namespace policy_names {
inline constexpr const char* kPpoStochastic = "PPO stochastic";
inline constexpr const char* kPpoDeterministic = "PPO deterministic";
inline constexpr const char* kDiffusion = "Diffusion";
inline constexpr const char* kMlpBc = "MLP BC";
}  // namespace policy_names

/// What every stage sees.
struct StageContext {
  const RunRequest& request;
  const PipelineConfig& config;
  RunDirectory& run;
  std::ostream& log;
};

/// Each stage returns the outputs (relative paths) that the manifest checksums.
std::vector<std::string> run_ppo_stage(const StageContext& context);
std::vector<std::string> run_collect_stage(const StageContext& context);
std::vector<std::string> run_filter_stage(const StageContext& context);
std::vector<std::string> run_bc_stage(const StageContext& context);
std::vector<std::string> run_ddpm_stage(const StageContext& context);
std::vector<std::string> run_eval_stage(const StageContext& context);
std::vector<std::string> run_report_stage(const StageContext& context);

/// What the eval stage evaluates, as lazy factories over the run's policy files: PPO stochastic and
/// deterministic (ppo stage), Diffusion (ddpm stage, sampled as the config says) and, when the
/// config has a bc section, MLP BC (bc stage).
std::vector<eval::NamedPolicy> evaluation_policies(const RunDirectory& run,
                                                   const PipelineConfig& config);

/// The stage whose output file one of evaluation_policies() loads ("ppo", "bc" or "ddpm").
std::string stage_writing(const std::string& policy);

/// Opens a run directory whose eval stage finished (for the report and comparisons); throws
/// std::invalid_argument naming the directory otherwise.
RunDirectory open_evaluated_run(const std::filesystem::path& root);

/// env_args of the datasets: {"env_name", "type", "env_kwargs"} as robomimic stores them.
std::string env_args_json(const PipelineConfig& config);

}  // namespace distill_pipeline
