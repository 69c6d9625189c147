#include "ppo/training_log.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ppo {
namespace {

// The log columns, in order, shared by the CSV header, the CSV rows and the JSON objects.
std::vector<std::pair<const char*, double>> columns(const UpdateStats& s) {
  return {{"iteration", static_cast<double>(s.iteration)},
          {"env_steps", static_cast<double>(s.env_steps)},
          {"episodes", static_cast<double>(s.episodes)},
          {"episodes_in_update", static_cast<double>(s.episodes_in_update)},
          {"mean_return", s.mean_return},
          {"mean_length", s.mean_length},
          {"success_rate", s.success_rate},
          {"learning_rate", s.learning_rate},
          {"policy_loss", s.policy_loss},
          {"value_loss", s.value_loss},
          {"entropy", s.entropy},
          {"approx_kl", s.approx_kl},
          {"clip_fraction", s.clip_fraction},
          {"explained_variance", s.explained_variance},
          {"steps_per_second", s.steps_per_second},
          {"epochs_run", static_cast<double>(s.epochs_run)}};
}

// A JSON string; info keys are identifiers set by env code, so only quotes and backslashes
// need escaping.
std::string quoted(const std::string& text) {
  std::string json = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') json += '\\';
    json += c;
  }
  return json + "\"";
}

std::string number(double value, const char* if_nan) {
  if (std::isnan(value)) return if_nan;
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

void open(std::ofstream& file, const std::string& path, bool append) {
  if (path.empty()) return;
  file.open(path, append ? std::ios::app : std::ios::trunc);
  if (!file) throw std::invalid_argument("training log: cannot open " + path + " for writing");
}

}  // namespace

TrainingLog::TrainingLog(const std::string& csv_path, const std::string& jsonl_path)
    : TrainingLog(csv_path, jsonl_path, false) {}

TrainingLog TrainingLog::append(const std::string& csv_path, const std::string& jsonl_path) {
  return TrainingLog(csv_path, jsonl_path, true);
}

TrainingLog::TrainingLog(const std::string& csv_path, const std::string& jsonl_path, bool append) {
  const bool csv_is_new = !append || !std::ifstream(csv_path).good();
  open(csv_, csv_path, append);
  open(jsonl_, jsonl_path, append);
  if (csv_.is_open() && csv_is_new) {
    std::string header;
    for (const auto& column : columns(UpdateStats{}))
      header += (header.empty() ? "" : ",") + std::string(column.first);
    csv_ << header << '\n';
  }
}

void TrainingLog::write(const UpdateStats& stats) {
  if (csv_.is_open()) {
    std::string row;
    for (const auto& column : columns(stats))
      row += (row.empty() ? "" : ",") + number(column.second, "");
    csv_ << row << '\n' << std::flush;
  }
  if (jsonl_.is_open()) jsonl_ << to_json(stats) << '\n' << std::flush;
}

std::string to_json(const UpdateStats& stats) {
  std::string json = "{";
  for (const auto& column : columns(stats)) {
    if (json.size() > 1) json += ",";
    json += quoted(column.first) + ":" + number(column.second, "null");
  }
  if (!stats.episode_end_info.empty()) {
    json += ",\"episode_end_info\":{";
    for (const EpisodeEndInfo& info : stats.episode_end_info) {
      if (json.back() != '{') json += ",";
      json += quoted(info.key) + ":{\"episodes\":" + std::to_string(info.episodes) +
              ",\"mean\":" + number(info.mean, "null") + ",\"max\":" + number(info.max, "null") +
              "}";
    }
    json += "}";
  }
  return json + "}";
}

std::string episode_end_summary(const UpdateStats& stats) {
  std::string summary;
  for (const EpisodeEndInfo& info : stats.episode_end_info) {
    char text[160];
    std::snprintf(text, sizeof text, " | %s %.3g (max %.3g)", info.key.c_str(), info.mean,
                  info.max);
    summary += text;
  }
  return summary;
}

std::string progress_line(const UpdateStats& s, std::int64_t num_iterations) {
  const auto fixed = [](double value, const char* format) {
    if (std::isnan(value)) return std::string("-");
    char text[32];
    std::snprintf(text, sizeof text, format, value);
    return std::string(text);
  };
  char line[256];
  std::snprintf(line, sizeof line,
                "iter %lld/%lld | steps %lld | return %s | len %s | success %s | kl %.4f | "
                "clip %.3f | ev %.3f | %.0f sps",
                static_cast<long long>(s.iteration), static_cast<long long>(num_iterations),
                static_cast<long long>(s.env_steps), fixed(s.mean_return, "%.1f").c_str(),
                fixed(s.mean_length, "%.1f").c_str(),
                fixed(100.0 * s.success_rate, "%.0f%%").c_str(), s.approx_kl, s.clip_fraction,
                s.explained_variance, s.steps_per_second);
  return line + episode_end_summary(s);
}

}  // namespace ppo
