// Stage filter: D_succ = {tau in D : r_s(tau) = 1}, the collected successes first (in seed
// order), then those kept from training, at most filter.max_trajectories.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "eval/atomic_file.hpp"

namespace distill_pipeline {

std::vector<std::string> run_filter_stage(const StageContext& context) {
  const FilterConfig& filter = context.config.filter;
  const TrajectoryDataset rollouts =
      read_trajectory_dataset(context.run.path(run_files::kRollouts));
  TrajectoryDataset successes;
  successes.env_args = rollouts.env_args;
  std::set<std::uint64_t> seeds;
  const auto keep = [&](const ppo::Trajectory& t) {
    if (static_cast<int>(successes.trajectories.size()) < filter.max_trajectories &&
        seeds.insert(t.seed).second) {
      successes.trajectories.push_back(t);
    }
  };
  for (const ppo::Trajectory& t : rollouts.trajectories) {
    if (t.success) keep(t);
  }
  const int from_collection = static_cast<int>(successes.trajectories.size());
  if (context.config.collect.keep_training_successes) {
    const TrajectoryDataset training =
        read_trajectory_dataset(context.run.path(run_files::kTrainingSuccesses));
    for (const ppo::Trajectory& t : training.trajectories) keep(t);
  }
  const int from_training = static_cast<int>(successes.trajectories.size()) - from_collection;

  int filled = 0;
  if (static_cast<int>(successes.trajectories.size()) < filter.min_trajectories) {
    if (!filter.fill_with_best_returns) {
      throw std::runtime_error(
          "filter: only " + std::to_string(successes.trajectories.size()) +
          " successful trajectories, fewer than filter.min_trajectories = " +
          std::to_string(filter.min_trajectories) +
          "; train PPO longer (ppo.total_timesteps) or roll out more (collect.max_episodes)");
    }
    std::vector<const ppo::Trajectory*> failures;
    for (const ppo::Trajectory& t : rollouts.trajectories) {
      if (!t.success) failures.push_back(&t);
    }
    std::stable_sort(failures.begin(), failures.end(), [](const auto* a, const auto* b) {
      return a->episode_return > b->episode_return;
    });
    for (const ppo::Trajectory* t : failures) {
      if (static_cast<int>(successes.trajectories.size()) >= filter.min_trajectories) break;
      keep(*t);
      ++filled;
    }
  }
  context.log << "[filter] " << successes.trajectories.size()
              << " trajectories: " << from_collection << " collected successes, " << from_training
              << " from training"
              << (filled ? ", " + std::to_string(filled) + " best failures (fill_with_best_returns)"
                         : "")
              << std::endl;
  write_trajectory_dataset(context.run.path(run_files::kSuccesses), successes);
  const nlohmann::json summary = {{"rollouts", rollouts.trajectories.size()},
                                  {"collected_successes", from_collection},
                                  {"training_successes", from_training},
                                  {"filled_with_best_failures", filled},
                                  {"trajectories", successes.trajectories.size()}};
  eval::write_file_atomically(context.run.path(run_files::kFilterSummary), summary.dump(2) + "\n");
  return {run_files::kSuccesses, run_files::kFilterSummary};
}

}  // namespace distill_pipeline
