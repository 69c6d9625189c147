#include "eval/episodes_csv.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace eval {

namespace {

const std::vector<std::string> kFixedColumns = {"policy",
                                                "seed",
                                                "success",
                                                "return",
                                                "length",
                                                "steps_to_success",
                                                "max_force_on_human",
                                                "mean_force_on_human",
                                                "steps_force_above_limit"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

std::string episodes_csv(const EvalReport& evaluation) {
  std::set<std::string> counter_names;
  for (const auto& episodes : evaluation.episodes) {
    for (const EpisodeMetrics& episode : episodes) {
      for (const auto& [counter, value] : episode.task_counters) counter_names.insert(counter);
    }
  }
  std::ostringstream csv;
  csv.precision(17);
  for (std::size_t i = 0; i < kFixedColumns.size(); ++i) csv << (i ? "," : "") << kFixedColumns[i];
  for (const std::string& counter : counter_names) csv << ',' << counter;
  csv << '\n';
  for (std::size_t p = 0; p < evaluation.policy_names.size(); ++p) {
    for (const EpisodeMetrics& e : evaluation.episodes[p]) {
      csv << evaluation.policy_names[p] << ',' << e.seed << ',' << (e.success ? 1 : 0) << ','
          << e.episode_return << ',' << e.length << ',' << e.steps_to_success << ','
          << e.max_force_on_human << ',' << e.mean_force_on_human << ','
          << e.steps_force_above_limit;
      for (const std::string& counter : counter_names) {
        csv << ',';
        const auto found = e.task_counters.find(counter);
        if (found != e.task_counters.end()) csv << found->second;
      }
      csv << '\n';
    }
  }
  return csv.str();
}

EvalReport parse_episodes_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(source + ": empty episodes file");
  const std::vector<std::string> header = split(line);
  if (header.size() < kFixedColumns.size() ||
      !std::equal(kFixedColumns.begin(), kFixedColumns.end(), header.begin())) {
    throw std::invalid_argument(source + ": line 1: expected the header '" + kFixedColumns[0] +
                                "," + kFixedColumns[1] + ",...' (got '" + line + "')");
  }
  EvalReport report;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    const std::string where = source + ": line " + std::to_string(line_number);
    if (fields.size() != header.size()) {
      throw std::invalid_argument(where + ": expected " + std::to_string(header.size()) +
                                  " fields (got " + std::to_string(fields.size()) + ")");
    }
    std::size_t column = 1;
    const auto number = [&](auto parse) {
      try {
        std::size_t used = 0;
        const auto value = parse(fields[column], &used);
        if (used != fields[column].size()) throw std::invalid_argument("trailing characters");
        ++column;
        return value;
      } catch (const std::exception&) {
        throw std::invalid_argument(where + ": column '" + header[column] +
                                    "' is not a number (got '" + fields[column] + "')");
      }
    };
    const auto as_double = [](const std::string& s, std::size_t* used) {
      return std::stod(s, used);
    };
    const auto as_long = [](const std::string& s, std::size_t* used) {
      return std::stoll(s, used);
    };
    const auto as_unsigned = [](const std::string& s, std::size_t* used) {
      return std::stoull(s, used);
    };
    EpisodeMetrics e;
    e.seed = number(as_unsigned);
    e.success = number(as_long) != 0;
    e.episode_return = number(as_double);
    e.length = static_cast<int>(number(as_long));
    e.steps_to_success = static_cast<int>(number(as_long));
    e.max_force_on_human = number(as_double);
    e.mean_force_on_human = number(as_double);
    e.steps_force_above_limit = static_cast<int>(number(as_long));
    while (column < header.size()) {
      if (fields[column].empty()) {
        ++column;
      } else {
        const std::string& counter = header[column];
        e.task_counters[counter] = number(as_double);
      }
    }
    const std::size_t policy = static_cast<std::size_t>(
        std::find(report.policy_names.begin(), report.policy_names.end(), fields[0]) -
        report.policy_names.begin());
    if (policy == report.policy_names.size()) {
      report.policy_names.push_back(fields[0]);
      report.episodes.emplace_back();
    }
    report.episodes[policy].push_back(e);
  }
  if (report.policy_names.empty()) throw std::invalid_argument(source + ": no episodes");
  for (const EpisodeMetrics& e : report.episodes[0]) report.seeds.push_back(e.seed);
  for (std::size_t p = 1; p < report.episodes.size(); ++p) {
    std::vector<std::uint64_t> seeds;
    for (const EpisodeMetrics& e : report.episodes[p]) seeds.push_back(e.seed);
    if (seeds != report.seeds) {
      throw std::invalid_argument(source + ": policy '" + report.policy_names[p] +
                                  "' was not evaluated on the same seeds as '" +
                                  report.policy_names[0] + "'");
    }
  }
  return report;
}

}  // namespace eval
