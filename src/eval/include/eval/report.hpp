#pragma once
// The experiment report: a Table-1-shaped Markdown table (task, policies' success rates with
// Wilson intervals, McNemar p), a risk table, and the same content as JSON.
#include <string>
#include <utility>
#include <vector>

#include "eval/evaluation.hpp"
#include "eval/mcnemar_test.hpp"
#include "eval/policy_summary.hpp"

namespace eval {

/// An exact McNemar test of `candidate` against `baseline` on their shared seeds.
struct PairedComparison {
  std::string baseline;
  std::string candidate;
  McNemarResult test;  // only_first counts baseline-only successes
};

/// One row of Table 1.
struct TaskResult {
  std::string task;
  std::vector<PolicySummary> policies;        // one column each, in this order
  std::vector<PairedComparison> comparisons;  // one p column each
  std::string reference;                      // the published figures for this task, if any
};

/// An image shown under the notes (a contact sheet of an episode), path relative to report.md.
struct ReportFigure {
  std::string caption;
  std::string path;
};

struct Report {
  std::string title;
  std::vector<TaskResult> tasks;
  std::vector<std::string> notes;      // lines under the tables: budgets, seeds, machine
  std::vector<ReportFigure> figures;   // "Episodes" section, in this order
};

/// Summarises every policy of `evaluation` and tests each (baseline, candidate) pair.
/// Throws std::invalid_argument for a pair naming an unknown policy.
TaskResult task_result(const std::string& task, const EvalReport& evaluation,
                       const std::vector<std::pair<std::string, std::string>>& pairs,
                       const BootstrapRequest& bootstrap);

/// report.md: Table 1 (success % with Wilson 95 % intervals, McNemar p) and a risk table per task.
std::string report_markdown(const Report& report);

/// report.json: every summary field, interval and test, pretty-printed.
std::string report_json(const Report& report);

}  // namespace eval
