#pragma once
// Paired evaluation: every policy runs on the same explicit list of episode seeds, in parallel.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "eval/episode_metrics.hpp"

namespace eval {

/// Builds a fresh environment; called once per worker thread.
using EnvironmentFactory = std::function<std::unique_ptr<Environment>()>;
/// Builds a fresh policy instance; called once per worker thread.
using PolicyFactory = std::function<std::unique_ptr<Policy>()>;

/// A policy to compare, under the name used in reports.
struct NamedPolicy {
  std::string name;
  PolicyFactory make;
};

/// What to evaluate and how; set field by field.
struct EvalRequest {
  std::vector<std::uint64_t> seeds;  // episode seeds, shared by every policy (paired design)
  int num_threads = 1;               // worker threads; results do not depend on it
  EpisodeRequest episode;            // per-episode options
  /// Called after each finished episode with (policy name, finished, total) of that policy;
  /// calls are serialised.
  std::function<void(const std::string&, std::size_t, std::size_t)> on_episode_done;
};

/// The episodes of each policy, index-aligned with EvalRequest::seeds.
struct EvalReport {
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> policy_names;              // in request order
  std::vector<std::vector<EpisodeMetrics>> episodes;  // [policy][seed index]
  /// The episodes of the named policy; throws std::invalid_argument for an unknown name.
  const std::vector<EpisodeMetrics>& of(const std::string& policy_name) const;
};

/// Evaluates each policy on every seed of `request`. Deterministic: the result depends only on
/// the factories and the seeds, not on num_threads or scheduling.
/// Throws std::invalid_argument for an empty seed list, no policies, duplicate policy names,
/// duplicate seeds, or num_threads < 1.
EvalReport evaluate(const EnvironmentFactory& make_environment,
                    const std::vector<NamedPolicy>& policies, const EvalRequest& request);

/// `count` consecutive seeds starting at `first`.
std::vector<std::uint64_t> consecutive_seeds(std::uint64_t first, int count);

}  // namespace eval
