#include "eval/parallel_for.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace eval {

void parallel_for(std::size_t count, int num_workers,
                  const std::function<void(std::size_t item, int worker)>& body) {
  if (num_workers < 1) {
    throw std::invalid_argument("parallel_for: num_workers must be >= 1 (got " +
                                std::to_string(num_workers) + ")");
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  const auto work = [&](int worker) {
    for (std::size_t item = next++; item < count && !failed; item = next++) {
      try {
        body(item, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int worker = 1; worker < num_workers; ++worker) threads.emplace_back(work, worker);
  work(0);
  for (std::thread& thread : threads) thread.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace eval
