#pragma once
// The JSON form of a policy's summary, shared by report.json and the comparison of two
// evaluations.
#include <nlohmann/json.hpp>

#include "eval/policy_summary.hpp"

namespace eval {

inline nlohmann::json interval_json(const Interval& interval) {
  return {{"lower", interval.lower}, {"upper", interval.upper}};
}

inline nlohmann::json summary_json(const PolicySummary& p) {
  return {{"name", p.name},
          {"episodes", p.episodes},
          {"successes", p.successes},
          {"success_rate", p.success_rate},
          {"success_interval_wilson95", interval_json(p.success_interval)},
          {"mean_return", p.mean_return},
          {"return_interval_bootstrap", interval_json(p.return_interval)},
          {"mean_length", p.mean_length},
          {"mean_steps_to_success", p.mean_steps_to_success},
          {"mean_max_force_on_human", p.mean_max_force_on_human},
          {"mean_force_on_human", p.mean_force_on_human},
          {"mean_steps_force_above_limit", p.mean_steps_force_above_limit},
          {"mean_task_counters", p.mean_task_counters}};
}

}  // namespace eval
