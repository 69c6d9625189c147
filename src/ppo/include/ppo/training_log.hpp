#pragma once
// Writes each UpdateStats as a CSV row and a JSONL object, and a progress line for people.
#include <fstream>
#include <ostream>
#include <string>

#include "ppo/update_stats.hpp"

namespace ppo {

class TrainingLog {
 public:
  /// Opens (truncating) the files; an empty path skips that format. Throws
  /// std::invalid_argument naming the path if a file cannot be opened.
  TrainingLog(const std::string& csv_path, const std::string& jsonl_path);
  /// Opens the files for appending (a resumed run); the CSV header is written only to a new file.
  static TrainingLog append(const std::string& csv_path, const std::string& jsonl_path);

  void write(const UpdateStats& stats);

 private:
  TrainingLog(const std::string& csv_path, const std::string& jsonl_path, bool append);

  std::ofstream csv_;
  std::ofstream jsonl_;
};

/// One line: "iter 12/75 | steps 49152 | return -612.3 | len 200 | success - | kl 0.0123 | 81k
/// sps", then the episode_end_summary.
std::string progress_line(const UpdateStats& stats, std::int64_t num_iterations);

/// " | distance 0.12 (max 0.9)" per episode-end info value: its mean and maximum over the episodes
/// of the update; empty when the env reported none.
std::string episode_end_summary(const UpdateStats& stats);

/// The stats as one JSON object (no trailing newline); NaN becomes null. The episode-end info
/// values follow as "episode_end_info": {key: {"episodes", "mean", "max"}}; the CSV keeps to the
/// fixed columns.
std::string to_json(const UpdateStats& stats);

}  // namespace ppo
