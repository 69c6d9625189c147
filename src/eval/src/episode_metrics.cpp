#include "eval/episode_metrics.hpp"

#include <algorithm>
#include <stdexcept>

namespace eval {

EpisodeMetrics run_episode(Environment& environment, Policy& policy, std::uint64_t seed,
                           const EpisodeRequest& request, const StepObserver& observer) {
  if (request.max_steps < 1) {
    throw std::invalid_argument("run_episode: max_steps must be >= 1 (got " +
                                std::to_string(request.max_steps) + ")");
  }
  EpisodeMetrics metrics;
  metrics.seed = seed;
  Eigen::VectorXd observation = environment.reset(seed);
  policy.reset(seed);
  if (observer) observer(0);
  double force_sum = 0.0;
  for (int step = 1; step <= request.max_steps; ++step) {
    StepOutcome outcome = environment.step(policy.act(observation));
    metrics.length = step;
    metrics.episode_return += outcome.reward;
    force_sum += outcome.force_on_human;
    metrics.max_force_on_human = std::max(metrics.max_force_on_human, outcome.force_on_human);
    metrics.steps_force_above_limit += outcome.force_on_human > request.force_limit;
    if (outcome.success && !metrics.success) {
      metrics.success = true;
      metrics.steps_to_success = step;
    }
    metrics.task_counters = std::move(outcome.task_counters);
    if (observer) observer(step);
    if (outcome.terminated || outcome.truncated) break;
    observation = std::move(outcome.observation);
  }
  metrics.mean_force_on_human = force_sum / metrics.length;
  return metrics;
}

}  // namespace eval
