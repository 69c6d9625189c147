#include "nn_core/threads.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

namespace nn_core {

namespace {
std::atomic<int> thread_count{1};
}

void set_num_threads(int threads) {
  if (threads < 1 || threads > 256) {
    throw std::invalid_argument("set_num_threads: threads must be in [1, 256], got " +
                                std::to_string(threads));
  }
  thread_count = threads;
}

int num_threads() {
  return thread_count;
}

}  // namespace nn_core
