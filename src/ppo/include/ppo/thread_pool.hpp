#pragma once
// A fixed pool of worker threads for data-parallel loops over independent items.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ppo {

class ThreadPool {
 public:
  /// num_threads counts the caller; 0 or 1 runs every loop inline on the caller.
  explicit ThreadPool(std::size_t num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t num_threads() const { return workers_.size() + 1; }

  /// Runs task(i) for every i in [0, count) and returns when all are done. Results are
  /// deterministic as long as each task writes only its own slots. The first exception a task
  /// throws is rethrown here after the loop finishes.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task);

 private:
  void worker_loop();
  void run_items();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  const std::function<void(std::size_t)>* task_ = nullptr;  // guarded by mutex_
  std::size_t count_ = 0;                                   // items of the current loop
  std::size_t next_item_ = 0;                               // guarded by mutex_
  std::size_t busy_workers_ = 0;                            // workers inside the current loop
  std::size_t generation_ = 0;                              // bumped per loop
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace ppo
