#pragma once
// The thread count for large matrix products. nn_core is single-threaded unless asked.

namespace nn_core {

/// Threads that linear (forward and backward) may use for a product of at least kParallelMinMacs
/// multiply-adds (process-wide, like torch.set_num_threads). 1 (the default) runs everything on
/// the calling thread. Results are deterministic for a given count; different counts may differ
/// in the last bits. Throws std::invalid_argument unless 1 <= threads <= 256.
void set_num_threads(int threads);
int num_threads();

/// Sets the thread count for its lifetime and then puts back the count it found (a training
/// stage that must not change the rest of the process).
class ScopedNumThreads {
 public:
  explicit ScopedNumThreads(int threads) : previous_(num_threads()) { set_num_threads(threads); }
  ~ScopedNumThreads() { set_num_threads(previous_); }
  ScopedNumThreads(const ScopedNumThreads&) = delete;
  ScopedNumThreads& operator=(const ScopedNumThreads&) = delete;

 private:
  int previous_;
};

/// Products smaller than this stay on one thread: starting threads costs more than they save.
constexpr long long kParallelMinMacs = 8ll << 20;

}  // namespace nn_core
