#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "assistive_sim/vector_env.hpp"

namespace assistive_sim {
namespace {

/// Every observation and reward of `steps` steps of `seeds.size()` Feeding envs under seeded
/// random actions, stepped on `num_threads` threads.
std::vector<double> rollout_bits(const TaskFactory& factory,
                                 const std::vector<std::uint64_t>& seeds, int steps,
                                 int num_threads) {
  EnvConfig config;
  config.terminate_on_success = false;
  VectorEnv envs(factory, static_cast<int>(seeds.size()), num_threads, config);
  std::vector<Eigen::VectorXd> observations;
  envs.reset(seeds, observations);
  std::vector<double> out;
  for (const auto& o : observations) out.insert(out.end(), o.data(), o.data() + o.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Eigen::VectorXd> actions(seeds.size(), Eigen::VectorXd(7));
  std::vector<StepResult> results;
  for (int s = 0; s < steps; ++s) {
    for (auto& a : actions) {
      for (Eigen::Index k = 0; k < a.size(); ++k) a[k] = unit(rng);
    }
    envs.step(actions, results);
    for (const StepResult& r : results) {
      out.insert(out.end(), r.observation.data(), r.observation.data() + r.observation.size());
      out.push_back(r.reward);
    }
  }
  return out;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(VectorEnv, TwoThreadsReproduceOneThreadBitwise) {
  const TaskFactory factory = task_factory("feeding");
  const std::vector<std::uint64_t> seeds = {1001, 1002, 1003, 1004};
  const std::vector<double> reference = rollout_bits(factory, seeds, 60, 1);
  for (int run = 0; run < 3; ++run) {
    EXPECT_TRUE(bitwise_equal(rollout_bits(factory, seeds, 60, 2), reference)) << "run " << run;
  }
}

}  // namespace
}  // namespace assistive_sim
