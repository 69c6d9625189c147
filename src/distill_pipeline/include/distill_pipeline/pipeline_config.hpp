#pragma once
// Every setting of one pipeline run, read from a YAML preset (config/<task>/<preset>.yaml) or a
// run directory's config.yaml; the two share one format.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assistive_sim/env.hpp"
#include "ddpm_policy/config.hpp"
#include "ddpm_policy/mlp_bc.hpp"
#include "ppo/config.hpp"
#include "ppo/policy.hpp"

namespace distill_pipeline {

/// The environment of every stage.
struct EnvConfig {
  bool terminate_on_success = true;  // the paper's modification (Table 1 note)
};

/// Stage collect: stochastic roll-outs of the trained PPO policy.
struct CollectConfig {
  int target_successes = 1000;  // stop after this many successes (the paper: 1000)
  // PPO's actions in the roll-outs: sampled (the paper's trajectories of the PPO policy) or its
  // mean action (an ablation: demonstrations without the exploration noise).
  ppo::ActionMode mode = ppo::ActionMode::kStochastic;
  int max_episodes = 20000;             // cap on roll-outs when successes are rare
  bool keep_training_successes = true;  // also keep successes PPO met while training (paper, end)
  std::uint64_t first_seed = 2000000;   // roll-out seeds first_seed, first_seed + 1, ...
  int threads = 2;                      // roll-out threads; results do not depend on it
};

/// Stage filter: the successful subset that the diffusion policy learns from.
struct FilterConfig {
  int max_trajectories = 1000;          // keep at most this many successes (first by seed)
  int min_trajectories = 1;             // fewer successes than this fails the run
  bool fill_with_best_returns = false;  // smoke tests only: fill up to min_trajectories with the
                                        // highest-return failures instead of failing
};

/// Stage eval: paired evaluation of PPO (stochastic, deterministic) and the diffusion policy.
struct EvalConfig {
  int episodes = 200;                  // per policy (the issue: >= 200 for paper)
  std::uint64_t first_seed = 1000000;  // episode seeds first_seed, first_seed + 1, ...
  int threads = 2;                     // evaluation threads; results do not depend on it
  int bootstrap_resamples = 2000;      // for the mean-return interval
};

struct PipelineConfig {
  std::string task;        // feeding, drinking, bed_bathing, arm_manipulation
  std::string preset;      // the preset it came from (quick, evening, paper, tiny, or custom)
  std::uint64_t seed = 1;  // master seed: PPO, collection and diffusion seeds derive from it
  EnvConfig env;
  ppo::Config ppo;  // ppo.seed = seed, ppo.env = task (set here, not in the file)
  CollectConfig collect;
  FilterConfig filter;
  // Stage bc: the MLP behaviour-cloning baseline on the same successes; absent (a config without
  // a bc section, as runs made before it existed): not trained. obs_dim and action_dim come from
  // the data; bc.seed = seed + 2.
  std::optional<ddpm_policy::MlpBcConfig> bc;
  ddpm_policy::Config ddpm;  // obs_dim and action_dim come from the data; ddpm.seed = seed + 1
  // Threads of the bc and ddpm training (`threads` in their sections; nn_core::set_num_threads).
  // Part of the config because the last bits of a result depend on the count. 1 when absent, as
  // in runs made before it existed, and then not written, so their config hashes stay as they
  // were.
  int bc_threads = 1;
  int ddpm_threads = 1;
  // The evaluated diffusion policy's sampling temperature (`noise_scale` in the ddpm section;
  // ddpm_policy::SampleRequest::noise_scale): 1, the model's distribution, when absent, and then
  // not written. Like ddpm.sampler it is eval's choice: a run changing it reuses the training.
  float ddpm_noise_scale = 1.0f;
  EvalConfig eval;
};

/// The tasks a preset may name.
const std::vector<std::string>& known_tasks();
/// The presets shipped for every task.
const std::vector<std::string>& known_presets();

/// config_dir/<task>/<preset>.yaml. Throws std::invalid_argument for an unknown task or preset.
std::filesystem::path preset_path(const std::filesystem::path& config_dir, const std::string& task,
                                  const std::string& preset);

/// Reads and validates the file. Errors are std::invalid_argument "config FILE: FIELD ...".
PipelineConfig load_pipeline_config(const std::filesystem::path& path);

/// The canonical YAML of `config` (every field, fixed order); load_pipeline_config reads it back
/// to an equal config, and its SHA-256 is the run's config hash.
std::string to_yaml(const PipelineConfig& config);

/// Replaces the master seed and the seeds derived from it.
void set_seed(PipelineConfig& config, std::uint64_t seed);

/// The env settings of every stage.
assistive_sim::EnvConfig env_config(const PipelineConfig& config);

}  // namespace distill_pipeline
