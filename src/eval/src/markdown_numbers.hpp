#pragma once
// How the Markdown tables of eval print numbers: percentages with one decimal, p-values with
// four, shared by the report and the comparison of two evaluations.
#include <cstdio>
#include <string>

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

inline std::string interval_percent(const Interval& interval) {
  return '[' + percent(interval.lower) + ", " + percent(interval.upper) + "] %";
}

}  // namespace eval::markdown
