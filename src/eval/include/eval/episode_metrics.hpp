#pragma once
// Per-episode metrics: success, return, length and risk measures, and their CSV form.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "eval/environment.hpp"
#include "eval/policy.hpp"

namespace eval {

/// The record of one evaluated episode.
struct EpisodeMetrics {
  std::uint64_t seed = 0;
  bool success = false;              // the success predicate held at some step
  double episode_return = 0.0;       // undiscounted sum of rewards
  int length = 0;                    // steps taken
  int steps_to_success = -1;         // first step (1-based) at which success held; -1 if never
  double max_force_on_human = 0.0;   // N, over the episode
  double mean_force_on_human = 0.0;  // N, mean over steps
  int steps_force_above_limit = 0;   // steps with force_on_human above the request's limit
  std::map<std::string, double> task_counters;  // final values of the task's counters
};

/// Options of one episode roll-out; set field by field.
struct EpisodeRequest {
  int max_steps = 1000;       // safety cap for environments without their own time limit
  double force_limit = 10.0;  // N; Assistive Gym's high-force threshold (r_high_target_force)
};

/// Called after reset (step 0) and after every step (1, 2, ...) of an episode.
using StepObserver = std::function<void(int step)>;

/// Rolls `policy` out in `environment` for one episode from `seed` and records its metrics;
/// `observer`, if set, sees the environment after reset and after every step.
EpisodeMetrics run_episode(Environment& environment, Policy& policy, std::uint64_t seed,
                           const EpisodeRequest& request, const StepObserver& observer = {});

}  // namespace eval
