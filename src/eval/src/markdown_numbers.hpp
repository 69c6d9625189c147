#pragma once
// How the Markdown tables of eval print numbers: percentages with one decimal, p-values with
// four, the task's counters as columns; shared by the report and the comparison of two
// evaluations.
#include <cstdio>
#include <set>
#include <string>

#include "eval/policy_summary.hpp"
#include "eval/wilson_interval.hpp"

namespace eval::markdown {

inline std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

inline std::string percent(double fraction) {
  return format("%.1f", 100.0 * fraction);
}

inline std::string p_value(double p) {
  return p < 1e-4 ? "< 0.0001" : format("%.4f", p);
}

/// Adds the names of `summary`'s task counters to `names` (the union is the counter columns).
inline void add_counter_names(const PolicySummary& summary, std::set<std::string>& names) {
  for (const auto& [name, value] : summary.mean_task_counters) names.insert(name);
}

/// The mean of one task counter with two decimals, "-" where the policy lacks it.
inline std::string mean_counter(const PolicySummary& summary, const std::string& name) {
  const auto found = summary.mean_task_counters.find(name);
  return found == summary.mean_task_counters.end() ? "-" : format("%.2f", found->second);
}

inline std::string interval_percent(const Interval& interval) {
  return '[' + percent(interval.lower) + ", " + percent(interval.upper) + "] %";
}

}  // namespace eval::markdown
