#include "eval/evaluation.hpp"

#include <algorithm>
#include <mutex>
#include <set>
#include <stdexcept>

#include "eval/parallel_for.hpp"

namespace eval {

const std::vector<EpisodeMetrics>& EvalReport::of(const std::string& policy_name) const {
  const auto found = std::find(policy_names.begin(), policy_names.end(), policy_name);
  if (found == policy_names.end()) {
    throw std::invalid_argument("EvalReport: no policy named '" + policy_name + "'");
  }
  return episodes[found - policy_names.begin()];
}

namespace {

void validate(const std::vector<NamedPolicy>& policies, const EvalRequest& request) {
  if (request.seeds.empty()) throw std::invalid_argument("evaluate: seeds must not be empty");
  if (policies.empty()) throw std::invalid_argument("evaluate: no policies to evaluate");
  if (request.num_threads < 1) {
    throw std::invalid_argument("evaluate: num_threads must be >= 1 (got " +
                                std::to_string(request.num_threads) + ")");
  }
  std::set<std::string> names;
  for (const NamedPolicy& policy : policies) {
    if (!names.insert(policy.name).second) {
      throw std::invalid_argument("evaluate: duplicate policy name '" + policy.name + "'");
    }
  }
  if (std::set<std::uint64_t>(request.seeds.begin(), request.seeds.end()).size() !=
      request.seeds.size()) {
    throw std::invalid_argument("evaluate: seeds must be distinct");
  }
}

}  // namespace

EvalReport evaluate(const EnvironmentFactory& make_environment,
                    const std::vector<NamedPolicy>& policies, const EvalRequest& request) {
  validate(policies, request);
  EvalReport report;
  report.seeds = request.seeds;
  const std::size_t total = request.seeds.size();
  const int workers = static_cast<int>(std::min<std::size_t>(request.num_threads, total));
  std::vector<std::unique_ptr<Environment>> environments(workers);
  for (auto& environment : environments) environment = make_environment();
  std::mutex progress_mutex;
  for (const NamedPolicy& named : policies) {
    std::vector<std::unique_ptr<Policy>> instances(workers);
    for (auto& instance : instances) instance = named.make();
    std::vector<EpisodeMetrics> episodes(total);
    std::size_t finished = 0;
    parallel_for(total, workers, [&](std::size_t item, int worker) {
      episodes[item] = run_episode(*environments[worker], *instances[worker], request.seeds[item],
                                   request.episode);
      if (request.on_episode_done) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        request.on_episode_done(named.name, ++finished, total);
      }
    });
    report.policy_names.push_back(named.name);
    report.episodes.push_back(std::move(episodes));
  }
  return report;
}

std::vector<std::uint64_t> consecutive_seeds(std::uint64_t first, int count) {
  if (count < 0) {
    throw std::invalid_argument("consecutive_seeds: count must be >= 0 (got " +
                                std::to_string(count) + ")");
  }
  std::vector<std::uint64_t> seeds(count);
  for (int i = 0; i < count; ++i) seeds[i] = first + i;
  return seeds;
}

}  // namespace eval
