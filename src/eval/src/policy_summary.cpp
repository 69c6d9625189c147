#include "eval/policy_summary.hpp"

#include <stdexcept>

namespace eval {

PolicySummary summarize(const std::string& name, const std::vector<EpisodeMetrics>& episodes,
                        const BootstrapRequest& bootstrap) {
  if (episodes.empty()) {
    throw std::invalid_argument("summarize: policy '" + name + "' has no episodes");
  }
  PolicySummary summary;
  summary.name = name;
  summary.episodes = static_cast<int>(episodes.size());
  std::vector<double> returns;
  std::map<std::string, int> counter_episodes;
  double success_steps = 0.0;
  for (const EpisodeMetrics& e : episodes) {
    summary.successes += e.success;
    if (e.success) success_steps += e.steps_to_success;
    returns.push_back(e.episode_return);
    summary.mean_return += e.episode_return;
    summary.mean_length += e.length;
    summary.mean_max_force_on_human += e.max_force_on_human;
    summary.mean_force_on_human += e.mean_force_on_human;
    summary.mean_steps_force_above_limit += e.steps_force_above_limit;
    for (const auto& [counter, value] : e.task_counters) {
      summary.mean_task_counters[counter] += value;
      ++counter_episodes[counter];
    }
  }
  const double n = summary.episodes;
  summary.success_rate = summary.successes / n;
  summary.success_interval = wilson_interval(summary.successes, summary.episodes);
  summary.mean_return /= n;
  summary.return_interval = bootstrap_mean_interval(returns, bootstrap);
  summary.mean_length /= n;
  summary.mean_steps_to_success = summary.successes > 0 ? success_steps / summary.successes : 0.0;
  summary.mean_max_force_on_human /= n;
  summary.mean_force_on_human /= n;
  summary.mean_steps_force_above_limit /= n;
  for (auto& [counter, total] : summary.mean_task_counters) total /= counter_episodes[counter];
  return summary;
}

std::vector<bool> success_flags(const std::vector<EpisodeMetrics>& episodes) {
  std::vector<bool> flags;
  flags.reserve(episodes.size());
  for (const EpisodeMetrics& e : episodes) flags.push_back(e.success);
  return flags;
}

}  // namespace eval
