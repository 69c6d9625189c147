// Stage ppo: train PPO for T_PPO steps (ppo.total_timesteps), checkpointing after every update,
// and keep the successful episodes it meets on the way (collect.keep_training_successes).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "distill_pipeline/progress.hpp"
#include "distill_pipeline/sim_ppo_env.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "eval/atomic_file.hpp"
#include "ppo/trainer.hpp"
#include "ppo/training_log.hpp"

namespace distill_pipeline {

namespace {

// Training-log lines of a resumed run up to its checkpoint (later ones are replayed).
std::vector<std::string> log_lines_until(const std::filesystem::path& path,
                                         std::int64_t iteration) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() &&
        nlohmann::json::parse(line).at("iteration").get<std::int64_t>() <= iteration) {
      lines.push_back(line);
    }
  }
  return lines;
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// Writes through a temporary sibling and renames, for writers that take a path.
template <class Write>
void publish(const std::filesystem::path& path, Write write) {
  std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path temporary = eval::temporary_sibling(path);
  write(temporary.string());
  std::filesystem::rename(temporary, path);
}

std::string format_number(double value, const char* pattern) {
  if (std::isnan(value)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

std::vector<std::string> run_ppo_stage(const StageContext& context) {
  const PipelineConfig& config = context.config;
  RunDirectory& run = context.run;
  ppo::Trainer trainer(config.ppo, sim_ppo_env_factory(config.task, env_config(config)));

  // Successes met during training, by seed (a resumed run meets the post-checkpoint ones again).
  std::map<std::uint64_t, ppo::Trajectory> successes;
  if (config.collect.keep_training_successes) {
    trainer.set_trajectory_hook([&](const ppo::Trajectory& t) {
      if (t.success) successes.emplace(t.seed, t);
    });
  }
  std::vector<std::string> log_lines;
  const std::filesystem::path checkpoint = run.path(run_files::kPpoCheckpoint);
  if (std::filesystem::exists(checkpoint)) {
    trainer.load_checkpoint(checkpoint.string());
    log_lines = log_lines_until(run.path(run_files::kPpoLog), trainer.iteration());
    if (std::filesystem::exists(run.path(run_files::kTrainingSuccesses))) {
      for (ppo::Trajectory& t :
           read_trajectory_dataset(run.path(run_files::kTrainingSuccesses)).trajectories) {
        successes.emplace(t.seed, std::move(t));
      }
    }
    context.log << "[ppo] resuming from update " << trainer.iteration() << " ("
                << trainer.env_steps() << " steps)" << std::endl;
  }

  const auto write_successes = [&] {
    TrajectoryDataset dataset;
    dataset.env_args = env_args_json(config);
    for (const auto& [seed, t] : successes) dataset.trajectories.push_back(t);
    write_trajectory_dataset(run.path(run_files::kTrainingSuccesses), dataset);
  };
  Progress progress(context.log, "ppo", "steps",
                    config.ppo.num_iterations() * config.ppo.batch_size(), trainer.env_steps());
  trainer.set_update_callback([&](const ppo::UpdateStats& stats) {
    log_lines.push_back(ppo::to_json(stats));
    // The log and the successes go first: a kill between the writes leaves lines and episodes
    // past the checkpoint, which the resume drops (log) or deduplicates by seed (successes).
    eval::write_file_atomically(run.path(run_files::kPpoLog), joined_lines(log_lines));
    write_successes();
    publish(checkpoint, [&](const std::string& path) { trainer.save_checkpoint(path); });
    progress.update(stats.env_steps, "return " + format_number(stats.mean_return, "%.2f") +
                                         " | success " + format_number(stats.success_rate, "%.2f") +
                                         " | kept successes " + std::to_string(successes.size()) +
                                         ppo::episode_end_summary(stats));
    if (stats.iteration == context.request.interrupt_ppo_after_update) {
      throw Interrupted("ppo: interrupted after update " + std::to_string(stats.iteration));
    }
  });
  trainer.train();
  eval::write_file_atomically(run.path(run_files::kPpoLog), joined_lines(log_lines));
  write_successes();
  publish(run.path(run_files::kPpoPolicy),
          [&](const std::string& path) { trainer.policy().save(path); });
  return {run_files::kPpoPolicy, run_files::kPpoLog, run_files::kTrainingSuccesses};
}

}  // namespace distill_pipeline
