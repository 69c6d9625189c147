// assistive_sim_bench: env steps per second with random actions (with and without resets) and
// reset time (median, p95), one JSON object per line. Each figure is given in wall-clock time and
// in the thread's CPU time ("cpu_" keys): on a machine shared with other jobs the CPU-time figures
// are what one uncontended core would give, the wall-clock ones include waiting for a core.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "assistive_sim/env.hpp"

namespace {

/// Wall-clock and thread CPU time, s.
struct Clock {
  double wall = 0.0, cpu = 0.0;
  static Clock now() {
    timespec cpu_time{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu_time);
    return Clock{
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(),
        static_cast<double>(cpu_time.tv_sec) + 1e-9 * cpu_time.tv_nsec};
  }
  Clock operator-(const Clock& start) const { return Clock{wall - start.wall, cpu - start.cpu}; }
  Clock& operator+=(const Clock& other) {
    wall += other.wall;
    cpu += other.cpu;
    return *this;
  }
};

/// Median and p95 of `samples` (sorted in place).
std::pair<double, double> median_p95(std::vector<double>& samples) {
  std::sort(samples.begin(), samples.end());
  const double median = samples[samples.size() / 2];
  const double p95 =
      samples[std::min(samples.size() - 1, static_cast<std::size_t>(0.95 * samples.size()))];
  return {median, p95};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace assistive_sim;
  try {
    std::string task = "feeding";
    int episodes = 10;
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      if (flag == "--task") {
        task = argv[++i];
      } else if (flag == "--episodes") {
        episodes = std::stoi(argv[++i]);
        if (episodes <= 0) throw std::invalid_argument("--episodes must be > 0");
      } else {
        throw std::invalid_argument(
            "unknown flag '" + flag +
            "' (usage: assistive_sim_bench [--task feeding] [--episodes N])");
      }
    }
    EnvConfig config;
    config.terminate_on_success = false;  // every episode runs the full 200 steps
    Env env = Env::make(task, config);
    std::mt19937_64 rng(1001);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    Eigen::VectorXd action(env.action_size());
    StepResult result;
    std::vector<double> reset_wall, reset_cpu;
    Clock stepping;
    long steps = 0;
    const Clock total_start = Clock::now();
    for (int e = 0; e < episodes; ++e) {
      const Clock reset_start = Clock::now();
      env.reset(1001 + static_cast<std::uint64_t>(e));
      const Clock reset_time = Clock::now() - reset_start;
      reset_wall.push_back(reset_time.wall);
      reset_cpu.push_back(reset_time.cpu);
      const Clock step_start = Clock::now();
      do {
        for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = uniform(rng);
        env.step(action, result);
        ++steps;
      } while (!result.truncated && !result.terminated);
      stepping += Clock::now() - step_start;
    }
    const Clock total = Clock::now() - total_start;
    const auto [median, p95] = median_p95(reset_wall);
    const auto [cpu_median, cpu_p95] = median_p95(reset_cpu);
    std::printf(
        "{\"bench\": \"assistive_sim_env\", \"task\": \"%s\", \"policy\": \"random\", "
        "\"threads\": 1, \"episodes\": %d, \"steps\": %ld, \"obs_size\": %d, \"action_size\": %d, "
        "\"steps_per_s\": %.1f, \"steps_per_s_with_resets\": %.1f, \"reset_ms_median\": %.3f, "
        "\"reset_ms_p95\": %.3f, \"cpu_steps_per_s\": %.1f, \"cpu_steps_per_s_with_resets\": %.1f, "
        "\"cpu_reset_ms_median\": %.3f, \"cpu_reset_ms_p95\": %.3f}\n",
        task.c_str(), episodes, steps, env.observation_size(), env.action_size(),
        steps / stepping.wall, steps / total.wall, 1e3 * median, 1e3 * p95, steps / stepping.cpu,
        steps / total.cpu, 1e3 * cpu_median, 1e3 * cpu_p95);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}
