#pragma once
// N environments of one task stepped together on a thread pool. Env i always runs on the same
// data and each env is independent, so results are identical for any thread count.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "assistive_sim/env.hpp"

namespace assistive_sim {

class VectorEnv {
 public:
  /// Makes `num_envs` envs with `factory` (which shares its descriptions among them) and a pool
  /// of `num_threads` workers (1: everything on the calling thread).
  VectorEnv(const TaskFactory& factory, int num_envs, int num_threads,
            const EnvConfig& config = {});
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  Env& env(int i) { return envs_.at(i); }

  /// Resets env i with seeds[i]; observations[i] receives its first observation.
  void reset(const std::vector<std::uint64_t>& seeds, std::vector<Eigen::VectorXd>& observations);
  /// Steps env i with actions[i]. Throws (on the calling thread, after all envs ran) the first
  /// error any env raised, e.g. a bad action; the envs that raised it are unchanged.
  void step(const std::vector<Eigen::VectorXd>& actions, std::vector<StepResult>& results);

 private:
  void run(const std::function<void(int)>& job);
  void worker(int index);

  std::vector<Env> envs_;
  // Threads that run jobs, the caller's included; fixed before any worker starts, because the
  // workers read it while the constructor is still filling threads_.
  int num_threads_ = 1;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable work_ready_, work_done_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
  std::vector<std::exception_ptr> errors_;  // (num_envs) of the last run
};

}  // namespace assistive_sim
