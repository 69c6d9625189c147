// assistive_sim_bench: env steps per second with random actions (with and without resets) and
// reset time (median, p95), one JSON object per line.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "assistive_sim/env.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    std::vector<double> reset_seconds;
    double step_seconds = 0.0;
    long steps = 0;
    const auto total_start = std::chrono::steady_clock::now();
    for (int e = 0; e < episodes; ++e) {
      const auto reset_start = std::chrono::steady_clock::now();
      env.reset(1001 + static_cast<std::uint64_t>(e));
      reset_seconds.push_back(seconds_since(reset_start));
      const auto step_start = std::chrono::steady_clock::now();
      do {
        for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = uniform(rng);
        env.step(action, result);
        ++steps;
      } while (!result.truncated && !result.terminated);
      step_seconds += seconds_since(step_start);
    }
    const double total_seconds = seconds_since(total_start);
    std::sort(reset_seconds.begin(), reset_seconds.end());
    const double median = reset_seconds[reset_seconds.size() / 2];
    const double p95 = reset_seconds[std::min(
        reset_seconds.size() - 1, static_cast<std::size_t>(0.95 * reset_seconds.size()))];
    std::printf(
        "{\"bench\": \"assistive_sim_env\", \"task\": \"%s\", \"policy\": \"random\", "
        "\"threads\": 1, \"episodes\": %d, \"steps\": %ld, \"obs_size\": %d, \"action_size\": %d, "
        "\"steps_per_s\": %.1f, \"steps_per_s_with_resets\": %.1f, \"reset_ms_median\": %.3f, "
        "\"reset_ms_p95\": %.3f}\n",
        task.c_str(), episodes, steps, env.observation_size(), env.action_size(),
        steps / step_seconds, steps / total_seconds, 1e3 * median, 1e3 * p95);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}
