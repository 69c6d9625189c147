#include "eval/report.hpp"

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "markdown_numbers.hpp"
#include "summary_json.hpp"

namespace eval {

TaskResult task_result(const std::string& task, const EvalReport& evaluation,
                       const std::vector<std::pair<std::string, std::string>>& pairs,
                       const BootstrapRequest& bootstrap) {
  TaskResult result;
  result.task = task;
  for (std::size_t i = 0; i < evaluation.policy_names.size(); ++i) {
    result.policies.push_back(
        summarize(evaluation.policy_names[i], evaluation.episodes[i], bootstrap));
  }
  for (const auto& [baseline, candidate] : pairs) {
    result.comparisons.push_back({baseline, candidate,
                                  mcnemar_exact(success_flags(evaluation.of(baseline)),
                                                success_flags(evaluation.of(candidate)))});
  }
  return result;
}

std::string report_markdown(const Report& report) {
  using markdown::format;
  using markdown::p_value;
  using markdown::percent;
  std::ostringstream md;
  md << "# " << report.title << "\n\n";
  for (const TaskResult& task : report.tasks) {
    md << "## " << task.task << "\n\n| Task |";
    for (const PolicySummary& policy : task.policies) md << ' ' << policy.name << " success |";
    md << " 95 % Wilson intervals |";
    for (const PairedComparison& c : task.comparisons) {
      md << " McNemar p (" << c.baseline << " vs " << c.candidate << ") |";
    }
    if (!task.reference.empty()) md << " Paper |";
    md << "\n|---|";
    for (std::size_t i = 0; i < task.policies.size() + 1 + task.comparisons.size(); ++i) {
      md << "---|";
    }
    if (!task.reference.empty()) md << "---|";
    md << "\n| " << task.task << " |";
    for (const PolicySummary& policy : task.policies) {
      md << ' ' << percent(policy.success_rate) << " % (" << policy.successes << "/"
         << policy.episodes << ") |";
    }
    md << ' ';
    for (std::size_t i = 0; i < task.policies.size(); ++i) {
      const Interval& interval = task.policies[i].success_interval;
      md << (i ? "; " : "") << markdown::interval_percent(interval);
    }
    md << " |";
    for (const PairedComparison& c : task.comparisons) md << ' ' << p_value(c.test.p_value) << " |";
    if (!task.reference.empty()) md << ' ' << task.reference << " |";
    md << "\n\n";

    std::set<std::string> counters;
    for (const PolicySummary& policy : task.policies) markdown::add_counter_names(policy, counters);
    md << "| Policy | mean return [95 % bootstrap] | mean length | steps to success | "
          "max force on human (N) | mean force (N) | steps above force limit |";
    for (const std::string& counter : counters) md << ' ' << counter << " |";
    md << "\n|---|---|---|---|---|---|---|";
    for (std::size_t i = 0; i < counters.size(); ++i) md << "---|";
    md << '\n';
    for (const PolicySummary& p : task.policies) {
      md << "| " << p.name << " | " << format("%.2f", p.mean_return) << " ["
         << format("%.2f", p.return_interval.lower) << ", "
         << format("%.2f", p.return_interval.upper) << "] | " << format("%.1f", p.mean_length)
         << " | " << (p.successes ? format("%.1f", p.mean_steps_to_success) : "-") << " | "
         << format("%.2f", p.mean_max_force_on_human) << " | "
         << format("%.2f", p.mean_force_on_human) << " | "
         << format("%.2f", p.mean_steps_force_above_limit) << " |";
      for (const std::string& counter : counters) {
        md << ' ' << markdown::mean_counter(p, counter) << " |";
      }
      md << '\n';
    }
    md << "\nMcNemar discordant pairs:";
    for (const PairedComparison& c : task.comparisons) {
      md << ' ' << c.baseline << " only " << c.test.only_first << ", " << c.candidate << " only "
         << c.test.only_second << ".";
    }
    md << "\n\n";
  }
  for (const std::string& note : report.notes) md << "- " << note << '\n';
  if (!report.figures.empty()) {
    md << "\n## Episodes\n";
    for (const ReportFigure& figure : report.figures) {
      md << "\n" << figure.caption << "\n\n![" << figure.caption << "](" << figure.path << ")\n";
    }
  }
  return md.str();
}

std::string report_json(const Report& report) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskResult& task : report.tasks) {
    nlohmann::json policies = nlohmann::json::array();
    for (const PolicySummary& p : task.policies) {
      policies.push_back(summary_json(p));
    }
    nlohmann::json comparisons = nlohmann::json::array();
    for (const PairedComparison& c : task.comparisons) {
      comparisons.push_back({{"baseline", c.baseline},
                             {"candidate", c.candidate},
                             {"test", "exact McNemar"},
                             {"baseline_only_successes", c.test.only_first},
                             {"candidate_only_successes", c.test.only_second},
                             {"p_value", c.test.p_value}});
    }
    tasks.push_back({{"task", task.task},
                     {"policies", policies},
                     {"comparisons", comparisons},
                     {"reference", task.reference}});
  }
  nlohmann::json figures = nlohmann::json::array();
  for (const ReportFigure& figure : report.figures) {
    figures.push_back({{"caption", figure.caption}, {"path", figure.path}});
  }
  return nlohmann::json{{"title", report.title},
                        {"tasks", tasks},
                        {"notes", report.notes},
                        {"figures", figures}}
             .dump(2) +
         "\n";
}

}  // namespace eval
