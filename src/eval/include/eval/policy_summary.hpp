#pragma once
// Aggregates of one policy's episodes: success rate with its Wilson interval, mean return with a
// bootstrap interval, and the mean risk measures.
#include <map>
#include <string>
#include <vector>

#include "eval/bootstrap_interval.hpp"
#include "eval/episode_metrics.hpp"
#include "eval/wilson_interval.hpp"

namespace eval {

struct PolicySummary {
  std::string name;
  int episodes = 0;
  int successes = 0;
  double success_rate = 0.0;
  Interval success_interval;  // Wilson 95 %
  double mean_return = 0.0;
  Interval return_interval;  // percentile bootstrap of the mean
  double mean_length = 0.0;
  double mean_steps_to_success = 0.0;  // over successful episodes; 0 when there are none
  double mean_max_force_on_human = 0.0;
  double mean_force_on_human = 0.0;
  double mean_steps_force_above_limit = 0.0;
  std::map<std::string, double> mean_task_counters;  // over episodes that report the counter
};

/// Summarises `episodes` (non-empty; throws std::invalid_argument otherwise).
PolicySummary summarize(const std::string& name, const std::vector<EpisodeMetrics>& episodes,
                        const BootstrapRequest& bootstrap);

/// The success flags of `episodes`, in order (the input of a paired test).
std::vector<bool> success_flags(const std::vector<EpisodeMetrics>& episodes);

}  // namespace eval
