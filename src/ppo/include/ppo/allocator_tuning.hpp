#pragma once
// Process-wide heap settings that suit training loops which allocate and free the same tensor
// sizes every minibatch.

namespace ppo {

/// Keeps freed heap memory in the process for reuse instead of handing it back to the OS. With
/// glibc's defaults the heap top is trimmed (and later faulted in again) on almost every
/// minibatch, because nn_core allocates each op's output and gradient afresh; on this machine
/// class that cost about 60 % of PPO's CPU time. Affects the whole process, so programs call it
/// once from main() (ppo_train, ppo_eval and ppo_bench do); a no-op without glibc.
void keep_freed_memory_for_reuse();

}  // namespace ppo
