#pragma once
// The per-episode CSV of an evaluation (eval/episodes.csv) and its parser, so that a report can
// be rebuilt from the file alone.
#include <string>

#include "eval/evaluation.hpp"

namespace eval {

/// One header row, then one row per (policy, seed) in policy then seed order. The counter columns
/// are the union of all counter names, sorted, empty where an episode lacks one.
std::string episodes_csv(const EvalReport& evaluation);

/// Parses episodes_csv output; `source` names the file in errors. Throws std::invalid_argument
/// naming the source, line and column for a malformed file, and for policies with different seeds.
EvalReport parse_episodes_csv(const std::string& text, const std::string& source);

}  // namespace eval
