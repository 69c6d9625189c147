// ppo_bench: trains Pendulum-v1 with RLtools' example settings (config/pendulum.yaml) and prints
// one JSON object per seed and a summary: training wall time and env steps until the
// deterministic policy's mean return over 100 episodes is >= -200, the final return, and env
// steps per second. Evaluation time is excluded from the training time. Both wall and process
// CPU seconds are reported: on a shared machine the CPU time is the comparable figure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <vector>

#include "ppo/bundled_envs.hpp"
#include "ppo/config.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/trainer.hpp"

namespace {

struct SeedResult {
  double seconds_to_threshold = std::numeric_limits<double>::quiet_NaN();
  double cpu_seconds_to_threshold = std::numeric_limits<double>::quiet_NaN();
  std::int64_t steps_to_threshold = -1;
  double train_seconds = 0.0;
  double train_cpu_seconds = 0.0;
  double final_return = 0.0;
  double steps_per_second = 0.0;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

const char* json_number(double value, char* buffer, std::size_t size) {
  if (std::isnan(value)) return "null";
  std::snprintf(buffer, size, "%.6g", value);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PPO Pendulum-v1 benchmark (JSON lines)."};
  std::string config_path = std::string(PPO_CONFIG_DIR) + "/pendulum.yaml";
  int seeds = 3;
  double threshold = -200.0;
  std::size_t eval_episodes = 100;
  app.add_option("--config", config_path, "training config")->capture_default_str();
  app.add_option("--seeds", seeds, "seeds 1..N")->capture_default_str();
  app.add_option("--threshold", threshold, "mean deterministic return to reach")
      ->capture_default_str();
  app.add_option("--eval-episodes", eval_episodes, "episodes per evaluation")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const ppo::Config base = ppo::load_config(config_path);
    const ppo::EnvFactory make_env = ppo::bundled_env_factory(base.env);
    ppo::EvalRequest request;
    request.seeds = ppo::seed_range(1000000, eval_episodes);
    request.num_envs = eval_episodes;
    std::vector<double> to_threshold, cpu_to_threshold, train_seconds, train_cpu_seconds,
        final_returns, sps;
    std::int64_t reached = 0;
    for (int s = 1; s <= seeds; ++s) {
      ppo::Config config = base;
      config.seed = static_cast<std::uint64_t>(s);
      ppo::Trainer trainer(config, make_env);
      SeedResult result;
      for (std::int64_t it = 1; it <= config.num_iterations(); ++it) {
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpu_start = std::clock();
        trainer.train_until(it);
        result.train_cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        result.train_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double mean_return = ppo::evaluate(trainer.policy(), make_env, request).mean_return();
        if (result.steps_to_threshold < 0 && mean_return >= threshold) {
          result.steps_to_threshold = trainer.env_steps();
          result.seconds_to_threshold = result.train_seconds;
          result.cpu_seconds_to_threshold = result.train_cpu_seconds;
        }
        result.final_return = mean_return;
      }
      result.steps_per_second = trainer.env_steps() / result.train_seconds;
      char a[32], b[32], c[32];
      std::printf(
          "{\"bench\":\"ppo_pendulum\",\"seed\":%d,\"num_envs\":%lld,\"num_steps\":%lld,"
          "\"iterations\":%lld,\"env_steps\":%lld,\"train_seconds\":%.4f,"
          "\"train_cpu_seconds\":%.4f,\"seconds_to_threshold\":%s,\"cpu_seconds_to_threshold\":%s,"
          "\"steps_to_threshold\":%lld,\"threshold\":%.1f,"
          "\"final_return\":%s,\"eval_episodes\":%zu,\"steps_per_second\":%.0f}\n",
          s, static_cast<long long>(config.num_envs), static_cast<long long>(config.num_steps),
          static_cast<long long>(config.num_iterations()),
          static_cast<long long>(trainer.env_steps()), result.train_seconds,
          result.train_cpu_seconds, json_number(result.seconds_to_threshold, a, sizeof a),
          json_number(result.cpu_seconds_to_threshold, c, sizeof c),
          static_cast<long long>(result.steps_to_threshold), threshold,
          json_number(result.final_return, b, sizeof b), eval_episodes, result.steps_per_second);
      std::fflush(stdout);
      if (result.steps_to_threshold >= 0) {
        ++reached;
        to_threshold.push_back(result.seconds_to_threshold);
        cpu_to_threshold.push_back(result.cpu_seconds_to_threshold);
      }
      train_seconds.push_back(result.train_seconds);
      train_cpu_seconds.push_back(result.train_cpu_seconds);
      final_returns.push_back(result.final_return);
      sps.push_back(result.steps_per_second);
    }
    char a[32], b[32];
    std::printf(
        "{\"bench\":\"ppo_pendulum_summary\",\"seeds\":%d,\"reached_threshold\":%lld,"
        "\"median_seconds_to_threshold\":%s,\"median_cpu_seconds_to_threshold\":%s,"
        "\"median_train_seconds\":%.4f,\"median_train_cpu_seconds\":%.4f,"
        "\"median_final_return\":%.1f,\"median_steps_per_second\":%.0f,"
        "\"anchor\":\"RLtools 0.76 s to -175 (same settings, one core)\"}\n",
        seeds, static_cast<long long>(reached),
        to_threshold.empty() ? "null" : json_number(median(to_threshold), a, sizeof a),
        cpu_to_threshold.empty() ? "null" : json_number(median(cpu_to_threshold), b, sizeof b),
        median(train_seconds), median(train_cpu_seconds), median(final_returns), median(sps));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
}
