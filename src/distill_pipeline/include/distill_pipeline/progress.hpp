#pragma once
// Progress lines of a long stage: "[ppo] 48000/400000 steps (12.0 %) | 2950 steps/s |
// ETA 1m59s | return -45.2 | success 0.12", at most one per interval and always the last one.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace distill_pipeline {

/// "45s", "1m59s", "2h03m".
std::string format_duration(double seconds);

class Progress {
 public:
  /// `done` counts from `start` (work already done before a resume, not counted in the rate).
  Progress(std::ostream& out, std::string stage, std::string unit, std::int64_t total,
           std::int64_t start = 0, double min_interval_seconds = 2.0);

  /// Reports `done` units with `detail` (e.g. "return -45.2 | success 0.12").
  void update(std::int64_t done, const std::string& detail = "");

  /// The line update() would print now.
  std::string line(std::int64_t done, const std::string& detail) const;

 private:
  std::ostream& out_;
  std::string stage_;
  std::string unit_;
  std::int64_t total_;
  std::int64_t start_;
  double min_interval_;
  std::chrono::steady_clock::time_point begin_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace distill_pipeline
