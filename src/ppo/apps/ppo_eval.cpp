// ppo_eval: plays a saved policy on fixed seeds and prints one JSON object with the results.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "ppo/bundled_envs.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/policy.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Evaluate a PPO policy (policy.safetensors or checkpoint.safetensors)."};
  std::string policy_path, env, mode = "deterministic";
  std::size_t episodes = 100, threads = 1;
  std::uint64_t first_seed = 1000000, sampling_seed = 0;
  app.add_option("policy", policy_path, "policy or checkpoint file")->required();
  app.add_option("--env", env, "bundled env (default: the one the policy was trained on)");
  app.add_option("--episodes", episodes, "episodes, on seeds first-seed, first-seed + 1, ...")
      ->capture_default_str();
  app.add_option("--first-seed", first_seed, "first reset seed")->capture_default_str();
  app.add_option("--mode", mode, "deterministic (mean action) or stochastic")
      ->check(CLI::IsMember({"deterministic", "stochastic"}))
      ->capture_default_str();
  app.add_option("--sampling-seed", sampling_seed, "noise seed of stochastic mode")
      ->capture_default_str();
  app.add_option("--threads", threads, "threads stepping the envs")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    ppo::Policy policy = ppo::Policy::load(policy_path);
    ppo::EvalRequest request;
    request.seeds = ppo::seed_range(first_seed, episodes);
    request.mode =
        mode == "deterministic" ? ppo::ActionMode::kDeterministic : ppo::ActionMode::kStochastic;
    request.sampling_seed = sampling_seed;
    request.num_threads = threads;
    const std::string env_name = env.empty() ? policy.config().env : env;
    const ppo::EvalReport report =
        ppo::evaluate(policy, ppo::bundled_env_factory(env_name), request);
    double sum_sq = 0.0;
    for (const auto& e : report.episodes)
      sum_sq +=
          (e.episode_return - report.mean_return()) * (e.episode_return - report.mean_return());
    const double std_return = report.episodes.empty() ? 0.0 : std::sqrt(sum_sq / episodes);
    const double success = report.success_rate();
    std::printf(
        "{\"policy\":\"%s\",\"env\":\"%s\",\"mode\":\"%s\",\"episodes\":%zu,\"first_seed\":%llu,"
        "\"mean_return\":%.6g,\"std_return\":%.6g,\"mean_length\":%.6g,\"success_rate\":%s}\n",
        policy_path.c_str(), env_name.c_str(), mode.c_str(), episodes,
        static_cast<unsigned long long>(first_seed), report.mean_return(), std_return,
        report.mean_length(), std::isnan(success) ? "null" : std::to_string(success).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
}
