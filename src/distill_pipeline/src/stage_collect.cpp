// Stage collect: D = stochastic roll-outs of the trained PPO policy from seeds first_seed,
// first_seed + 1, ..., until collect.target_successes successes or collect.max_episodes, or
// until the filter's minimum is out of reach (the run would fail there after hours of roll-outs).
#include <algorithm>
#include <cstdio>
#include <string>

#include "distill_pipeline/progress.hpp"
#include "distill_pipeline/sim_ppo_env.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "eval/wilson_interval.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/seeding.hpp"

namespace distill_pipeline {

namespace {

// Roll-outs per batch: enough to keep the threads busy; the stop rule below makes the result
// independent of it (the early stop, checked between batches, only ends runs that the filter
// then fails).
constexpr int kBatchEpisodes = 64;
// Episodes played side by side within a batch (envs built per batch).
constexpr int kEnvsPerBatch = 16;

// Successes the filter still needs from the roll-outs: filter.min_trajectories less those PPO
// met while training (when kept); 0 when the filter fills up with failures instead of failing.
int successes_needed_by_the_filter(const StageContext& context) {
  const PipelineConfig& config = context.config;
  if (config.filter.fill_with_best_returns) return 0;
  int from_training = 0;
  if (config.collect.keep_training_successes) {
    from_training =
        static_cast<int>(read_trajectory_dataset(context.run.path(run_files::kTrainingSuccesses))
                             .trajectories.size());
  }
  return std::max(0, config.filter.min_trajectories - from_training);
}

// Whether the `needed` successes are out of reach: even at the upper end of the 95 % Wilson
// interval of the success rate so far, the roll-outs left would not bring them. Writes why.
bool out_of_reach(int successes, int episodes, int max_episodes, int needed, std::string& why) {
  if (successes >= needed || episodes == 0) return false;
  const double rate = eval::wilson_interval(successes, episodes).upper;
  const double reachable = successes + rate * (max_episodes - episodes);
  if (reachable >= needed) return false;
  char rate_text[16], reachable_text[24];
  std::snprintf(rate_text, sizeof rate_text, "%.4f", rate);
  std::snprintf(reachable_text, sizeof reachable_text, "%.0f", reachable);
  why = "stopped early: " + std::to_string(successes) + " successes in " +
        std::to_string(episodes) + " roll-outs; at " + rate_text +
        ", the upper end of the 95 % interval of that rate, the " +
        std::to_string(max_episodes - episodes) +
        " roll-outs left to collect.max_episodes would bring about " + reachable_text +
        ", short of the " + std::to_string(needed) +
        " the filter needs (filter.min_trajectories less the training successes kept)";
  return true;
}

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
  const int needed = successes_needed_by_the_filter(context);
  std::string stopped_early;
  Progress progress(context.log, "collect", "successes", collect.target_successes);
  while (successes < collect.target_successes && episodes < collect.max_episodes &&
         !out_of_reach(successes, episodes, collect.max_episodes, needed, stopped_early)) {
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
  if (!stopped_early.empty()) {
    context.log << "[collect] " << stopped_early << std::endl;
  } else {
    context.log << "[collect] " << successes << " successes in " << episodes << " roll-outs"
                << (successes < collect.target_successes ? " (stopped at collect.max_episodes)"
                                                         : "")
                << std::endl;
  }
  write_trajectory_dataset(context.run.path(run_files::kRollouts), dataset);
  return {run_files::kRollouts};
}

}  // namespace distill_pipeline
