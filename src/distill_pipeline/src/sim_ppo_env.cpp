#include "distill_pipeline/sim_ppo_env.hpp"

namespace distill_pipeline {

namespace {

ppo::Box to_box(const assistive_sim::Bounds& bounds) {
  ppo::Box box;
  box.low.assign(bounds.low.data(), bounds.low.data() + bounds.low.size());
  box.high.assign(bounds.high.data(), bounds.high.data() + bounds.high.size());
  return box;
}

void copy(const Eigen::VectorXd& from, std::vector<float>& to) {
  to.resize(from.size());
  for (Eigen::Index i = 0; i < from.size(); ++i) to[i] = static_cast<float>(from[i]);
}

}  // namespace

SimPpoEnv::SimPpoEnv(assistive_sim::Env env)
    : env_(std::move(env)),
      observation_space_(to_box(env_.observation_bounds())),
      action_space_(to_box(env_.action_bounds())),
      action_(env_.action_size()) {}

void SimPpoEnv::reset(std::uint64_t seed, std::vector<float>& observation) {
  copy(env_.reset(seed), observation);
}

void SimPpoEnv::step(const std::vector<float>& action, ppo::StepResult& result) {
  for (std::size_t i = 0; i < action.size(); ++i) action_[i] = action[i];
  env_.step(action_, result_);
  copy(result_.observation, result.observation);
  result.reward = result_.reward;
  result.terminated = result_.terminated;
  result.truncated = result_.truncated;
  result.info.clear();
  result.info.set("success", result_.info.success ? 1.0 : 0.0);
  for (const assistive_sim::TaskCounter& counter : result_.info.counters) {
    result.info.set(counter.name, counter.value);
  }
}

ppo::EnvFactory sim_ppo_env_factory(const std::string& task,
                                    const assistive_sim::EnvConfig& config) {
  // One task factory: its envs share the task's read-only descriptions (robot, human, props).
  const auto make_task =
      std::make_shared<const assistive_sim::TaskFactory>(assistive_sim::task_factory(task));
  return [make_task, config] {
    return std::make_unique<SimPpoEnv>(assistive_sim::Env((*make_task)(), config));
  };
}

}  // namespace distill_pipeline
