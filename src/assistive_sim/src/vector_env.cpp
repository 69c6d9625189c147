#include "assistive_sim/vector_env.hpp"

#include <stdexcept>

namespace assistive_sim {

VectorEnv::VectorEnv(const TaskFactory& factory, int num_envs, int num_threads,
                     const EnvConfig& config) {
  if (num_envs <= 0) {
    throw std::invalid_argument("VectorEnv: num_envs must be > 0 (got " + std::to_string(num_envs) +
                                ")");
  }
  if (num_threads <= 0) {
    throw std::invalid_argument("VectorEnv: num_threads must be > 0 (got " +
                                std::to_string(num_threads) + ")");
  }
  envs_.reserve(static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i) envs_.emplace_back(factory(), config);
  errors_.resize(envs_.size());
  num_threads_ = num_threads;
  for (int t = 1; t < num_threads; ++t) threads_.emplace_back(&VectorEnv::worker, this, t);
}

VectorEnv::~VectorEnv() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (auto& thread : threads_) thread.join();
}

void VectorEnv::worker(int index) {
  long seen = 0;
  const int stride = num_threads_;
  for (;;) {
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_ready_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
    }
    for (int i = index; i < size(); i += stride) (*job)(i);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) work_done_.notify_one();
    }
  }
}

void VectorEnv::run(const std::function<void(int)>& job) {
  std::fill(errors_.begin(), errors_.end(), nullptr);
  const auto guarded = [&](int i) {
    try {
      job(i);
    } catch (...) {
      errors_[static_cast<std::size_t>(i)] = std::current_exception();
    }
  };
  const std::function<void(int)> task = guarded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &task;
    pending_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  work_ready_.notify_all();
  const int stride = num_threads_;
  for (int i = 0; i < size(); i += stride) task(i);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    work_done_.wait(lock, [&] { return pending_ == 0; });
  }
  for (const auto& error : errors_) {
    if (error) std::rethrow_exception(error);
  }
}

void VectorEnv::reset(const std::vector<std::uint64_t>& seeds,
                      std::vector<Eigen::VectorXd>& observations) {
  if (seeds.size() != envs_.size()) {
    throw std::invalid_argument("VectorEnv::reset: seeds: wrong size: expected " +
                                std::to_string(envs_.size()) + ", got " +
                                std::to_string(seeds.size()));
  }
  observations.resize(envs_.size());
  run([&](int i) { envs_[i].reset(seeds[i], observations[i]); });
}

void VectorEnv::step(const std::vector<Eigen::VectorXd>& actions,
                     std::vector<StepResult>& results) {
  if (actions.size() != envs_.size()) {
    throw std::invalid_argument("VectorEnv::step: actions: wrong size: expected " +
                                std::to_string(envs_.size()) + ", got " +
                                std::to_string(actions.size()));
  }
  results.resize(envs_.size());
  run([&](int i) { envs_[i].step(actions[i], results[i]); });
}

}  // namespace assistive_sim
