#pragma once
// The thread count for large matrix products. nn_core is single-threaded unless asked.

namespace nn_core {

/// Threads that linear (forward and backward) may use for a product of at least kParallelMinMacs
/// multiply-adds (process-wide, like torch.set_num_threads). 1 (the default) runs everything on
/// the calling thread. Results are deterministic for a given count; different counts may differ
/// in the last bits. Throws std::invalid_argument unless 1 <= threads <= 256.
void set_num_threads(int threads);
int num_threads();

/// Products smaller than this stay on one thread: starting threads costs more than they save.
constexpr long long kParallelMinMacs = 8ll << 20;

}  // namespace nn_core
