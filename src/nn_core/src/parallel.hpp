#pragma once
// Splitting a product's independent rows across the threads set by set_num_threads.

#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

#include "nn_core/threads.hpp"

namespace nn_core::detail {

/// Calls body(begin, end) on disjoint ranges covering [0, count): on the calling thread alone
/// when macs < kParallelMinMacs or one thread is set, else on up to num_threads() threads.
template <class Body>
void parallel_rows(int64_t count, int64_t macs, Body&& body) {
  const int64_t threads = std::min<int64_t>(num_threads(), count);
  if (threads <= 1 || macs < kParallelMinMacs) {
    body(int64_t{0}, count);
    return;
  }
  const int64_t chunk = (count + threads - 1) / threads;
  std::vector<std::thread> workers;
  for (int64_t begin = chunk; begin < count; begin += chunk) {
    workers.emplace_back(
        [&body, begin, end = std::min(count, begin + chunk)] { body(begin, end); });
  }
  body(int64_t{0}, std::min(count, chunk));
  for (std::thread& worker : workers) worker.join();
}

}  // namespace nn_core::detail
