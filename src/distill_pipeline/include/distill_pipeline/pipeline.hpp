#pragma once
// The paper's algorithm as stages over one run directory:
//   ppo -> collect -> filter -> bc -> ddpm -> eval -> report
// (bc, the MLP behaviour-cloning baseline, runs only when the config has a bc section)
// Each finished stage is recorded in manifest.json with its outputs' checksums; rerunning the
// same request skips finished stages, and an interrupted stage continues from its checkpoint.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "distill_pipeline/pipeline_config.hpp"
#include "eval/episode_metrics.hpp"
#include "eval/evaluation_comparison.hpp"

namespace distill_pipeline {

/// The stage names, in order.
const std::vector<std::string>& stage_names();

struct RunRequest {
  PipelineConfig config;
  std::filesystem::path out;     // the run directory
  bool overwrite = false;        // replace a run directory that holds a different config
  std::ostream* log = nullptr;   // progress lines; null is silent
  std::string stop_after_stage;  // return once this stage is finished ("" runs every stage)
  // Another run directory: its finished stages whose inputs equal this run's (the config sections
  // of the stage and of the stages before it) are copied instead of run, so that an ablation of
  // the ddpm or eval section reuses the PPO policy and the data. Empty: run everything here.
  std::filesystem::path reuse_from;
  // Test hooks that simulate a kill right after a checkpoint (-1: off); run_pipeline then
  // throws Interrupted.
  std::int64_t interrupt_ppo_after_update = -1;
  int interrupt_bc_after_epoch = -1;
  int interrupt_ddpm_after_epoch = -1;
};

/// Thrown by the test hooks of RunRequest.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs every unfinished stage. Throws std::invalid_argument for a run directory that holds a
/// different config (without overwrite), std::runtime_error when a stage fails (e.g. too few
/// successes), Interrupted from the test hooks.
void run_pipeline(const RunRequest& request);

/// Rewrites eval/report.md, eval/report.json and the plots of a run whose eval stage finished.
/// Throws std::invalid_argument naming the missing or malformed file.
void write_report(const std::filesystem::path& run_root, std::ostream* log);

/// The same policies of two runs whose eval stage finished (a run and its ablation), paired on
/// the evaluation seeds both ran, from their eval/episodes.csv; `policies` empty compares every
/// policy both have. Throws std::invalid_argument naming the run or file at fault (no finished
/// eval stage, a malformed file, runs of two tasks, a policy one run lacks, no shared seed).
eval::EvaluationComparison compare_runs(const std::filesystem::path& first_run,
                                        const std::filesystem::path& second_run,
                                        const std::vector<std::string>& policies);

/// Plays one episode of `policy` (a name of the eval stage: "PPO stochastic", "PPO deterministic",
/// "Diffusion", "MLP BC") of the run from `seed`, as the eval stage plays it, and writes one JSON
/// line after the reset and after every step (action, reward and its terms, the task's counters,
/// force on the person, success, observation), then a "summary" line with the episode's metrics,
/// which it returns. Throws std::invalid_argument naming the run and the policy or stage at fault
/// (no such policy, its stage not finished).
eval::EpisodeMetrics trace_episode(const std::filesystem::path& run_root, const std::string& policy,
                                   std::uint64_t seed, std::ostream& out);

}  // namespace distill_pipeline
