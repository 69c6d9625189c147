#include "distill_pipeline/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace distill_pipeline {

std::string format_duration(double seconds) {
  char buffer[32];
  const long long s = std::llround(std::max(0.0, seconds));
  if (s < 60) {
    std::snprintf(buffer, sizeof buffer, "%llds", s);
  } else if (s < 3600) {
    std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  }
  return buffer;
}

Progress::Progress(std::ostream& out, std::string stage, std::string unit, std::int64_t total,
                   std::int64_t start, double min_interval_seconds)
    : out_(out),
      stage_(std::move(stage)),
      unit_(std::move(unit)),
      total_(total),
      start_(start),
      min_interval_(min_interval_seconds),
      begin_(std::chrono::steady_clock::now()),
      last_print_(begin_) {}

std::string Progress::line(std::int64_t done, const std::string& detail) const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  const double rate = elapsed > 0.0 ? (done - start_) / elapsed : 0.0;
  char head[160];
  std::snprintf(head, sizeof head, "[%s] %lld/%lld %s (%.1f %%) | %.0f %s/s | ", stage_.c_str(),
                static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(),
                total_ > 0 ? 100.0 * done / total_ : 100.0, rate, unit_.c_str());
  std::string text = head;
  if (done >= total_) {
    text += "done in " + format_duration(elapsed);
  } else {
    text += "ETA " + (rate > 0.0 ? format_duration((total_ - done) / rate) : std::string("?"));
  }
  if (!detail.empty()) text += " | " + detail;
  return text;
}

void Progress::update(std::int64_t done, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  const bool due =
      !printed_ || std::chrono::duration<double>(now - last_print_).count() >= min_interval_;
  if (!due && done < total_) return;
  out_ << line(done, detail) << std::endl;
  last_print_ = now;
  printed_ = true;
}

}  // namespace distill_pipeline
