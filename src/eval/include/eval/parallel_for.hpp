#pragma once
// A fixed pool of worker threads over independent work items (seed-addressed episodes).
#include <cstddef>
#include <functional>

namespace eval {

/// Calls `body(item, worker)` for every item in [0, count) on `num_workers` threads; `worker` in
/// [0, num_workers) lets the body use per-thread state (an env and a policy each). Items are
/// handed out in order; results must be stored by item so that they do not depend on scheduling.
/// The first exception thrown by a body stops the hand-out and is rethrown after all threads join.
/// Throws std::invalid_argument if num_workers < 1.
void parallel_for(std::size_t count, int num_workers,
                  const std::function<void(std::size_t item, int worker)>& body);

}  // namespace eval
