// Stage collect: D = stochastic roll-outs of the trained PPO policy from seeds first_seed,
// first_seed + 1, ..., until collect.target_successes successes or collect.max_episodes.
#include <algorithm>
#include <cstdio>

#include "distill_pipeline/progress.hpp"
#include "distill_pipeline/sim_ppo_env.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/seeding.hpp"

namespace distill_pipeline {

namespace {

// Roll-outs per batch: enough to keep the threads busy; the stop rule below makes the result
// independent of it.
constexpr int kBatchEpisodes = 64;
// Episodes played side by side within a batch (envs built per batch).
constexpr int kEnvsPerBatch = 16;

}  // namespace

std::vector<std::string> run_collect_stage(const StageContext& context) {
  const PipelineConfig& config = context.config;
  const CollectConfig& collect = config.collect;
  ppo::Policy policy = ppo::Policy::load(context.run.path(run_files::kPpoPolicy).string());
  const ppo::EnvFactory make_env = sim_ppo_env_factory(config.task, env_config(config));

  TrajectoryDataset dataset;
  dataset.env_args = env_args_json(config);
  int successes = 0;
  int episodes = 0;
  Progress progress(context.log, "collect", "successes", collect.target_successes);
  while (successes < collect.target_successes && episodes < collect.max_episodes) {
    ppo::EvalRequest request;
    const int count = std::min(kBatchEpisodes, collect.max_episodes - episodes);
    request.seeds = ppo::seed_range(collect.first_seed + episodes, count);
    request.mode = collect.mode;
    request.sampling_seed = ppo::mix_seed(config.seed, 2);  // stream 2: collection noise
    request.num_envs = static_cast<std::size_t>(std::min(kEnvsPerBatch, count));
    request.num_threads = static_cast<std::size_t>(collect.threads);
    std::vector<ppo::Trajectory> batch;
    ppo::evaluate(policy, make_env, request, [&](const ppo::Trajectory& t) { batch.push_back(t); });
    std::sort(batch.begin(), batch.end(),
              [](const ppo::Trajectory& a, const ppo::Trajectory& b) { return a.seed < b.seed; });
    // Keep the roll-outs in seed order up to the target-th success: the dataset is the same
    // prefix of the seed sequence whatever the batch size and thread count.
    for (ppo::Trajectory& t : batch) {
      if (successes >= collect.target_successes) break;
      successes += t.success;
      ++episodes;
      dataset.trajectories.push_back(std::move(t));
    }
    char detail[96];
    std::snprintf(detail, sizeof detail, "%d roll-outs | success rate %.3f", episodes,
                  static_cast<double>(successes) / episodes);
    progress.update(successes, detail);
  }
  context.log << "[collect] " << successes << " successes in " << episodes << " roll-outs"
              << (successes < collect.target_successes ? " (stopped at collect.max_episodes)" : "")
              << std::endl;
  write_trajectory_dataset(context.run.path(run_files::kRollouts), dataset);
  return {run_files::kRollouts};
}

}  // namespace distill_pipeline
