#pragma once
// The same policies in two evaluations (a run and its ablation, two sampling settings, two
// builds of the simulation), paired on the episode seeds they share: success with Wilson
// intervals, an exact McNemar test per policy, and the risk measures side by side.
#include <cstddef>
#include <string>
#include <vector>

#include "eval/bootstrap_interval.hpp"
#include "eval/evaluation.hpp"
#include "eval/mcnemar_test.hpp"
#include "eval/policy_summary.hpp"

namespace eval {

/// One policy in both evaluations, on the shared seeds.
struct PolicyChange {
  std::string policy;
  PolicySummary first;
  PolicySummary second;
  McNemarResult test;  // only_first: seeds where only the first evaluation's episode succeeded
};

struct EvaluationComparison {
  std::string first_label;  // e.g. the run directory
  std::string second_label;
  std::size_t shared_seeds = 0;       // episodes compared per policy
  std::size_t first_only_seeds = 0;   // seeds of the first evaluation missing from the second
  std::size_t second_only_seeds = 0;  // and the other way round
  std::vector<PolicyChange> policies;
};

/// Compares `policies` (empty: every policy both evaluations have, in the first's order) of
/// `first` and `second` on the seeds both evaluated, in the first's seed order. Throws
/// std::invalid_argument naming the label when a named policy is missing from one evaluation,
/// when the two share no policy, and when they share no seed.
EvaluationComparison compare_evaluations(const EvalReport& first, const std::string& first_label,
                                         const EvalReport& second, const std::string& second_label,
                                         const std::vector<std::string>& policies,
                                         const BootstrapRequest& bootstrap);

/// A success table (both rates with Wilson intervals, the change in points, the discordant
/// counts, McNemar p) and a risk table (mean force, steps above the force limit, the task's
/// counters, first -> second).
std::string comparison_markdown(const EvaluationComparison& comparison);

/// Every field of the comparison, pretty-printed.
std::string comparison_json(const EvaluationComparison& comparison);

}  // namespace eval
