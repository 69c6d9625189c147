#include "ppo/vector_env.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "ppo/seeding.hpp"

namespace ppo {

std::uint64_t episode_seed(std::uint64_t seed, std::size_t env_index, std::uint64_t episode) {
  return mix_seed(mix_seed(seed, env_index), episode);
}

VectorEnv::VectorEnv(const EnvFactory& make_env, std::size_t num_envs, std::uint64_t seed,
                     std::size_t num_threads)
    : seed_(seed), pool_(std::min(num_threads, num_envs)) {
  if (num_envs == 0) throw std::invalid_argument("VectorEnv: num_envs must be > 0 (got 0)");
  if (!make_env) throw std::invalid_argument("VectorEnv: make_env is empty");
  slots_.reserve(num_envs);
  for (std::size_t i = 0; i < num_envs; ++i) {
    std::unique_ptr<Env> env = make_env();
    if (!env) throw std::invalid_argument("VectorEnv: make_env returned null");
    if (i == 0) {
      observation_space_ = env->observation_space();
      action_space_ = env->action_space();
      observation_space_.validate("VectorEnv: observation space");
      action_space_.validate("VectorEnv: action space");
    } else if (env->observation_space().size() != obs_dim() ||
               env->action_space().size() != act_dim()) {
      throw std::invalid_argument("VectorEnv: env " + std::to_string(i) +
                                  " has different observation or action sizes than env 0");
    }
    slots_.emplace_back(std::move(env), EpisodeRecorder(i, obs_dim(), act_dim(), false));
  }
  observations_.assign(num_envs * obs_dim(), 0.0f);
}

void VectorEnv::set_trajectory_hook(TrajectoryHook hook) {
  hook_ = std::move(hook);
  for (std::size_t i = 0; i < slots_.size(); ++i)
    slots_[i].recorder = EpisodeRecorder(i, obs_dim(), act_dim(), static_cast<bool>(hook_));
}

std::uint64_t VectorEnv::current_seed(std::size_t env_index) const {
  return episode_seed(seed_, env_index, slots_.at(env_index).episode_index);
}

const StepResult& VectorEnv::last_result(std::size_t env_index) const {
  return slots_.at(env_index).result;
}

void VectorEnv::begin_episode(std::size_t env_index) {
  Slot& slot = slots_[env_index];
  const std::uint64_t seed = current_seed(env_index);
  std::vector<float>& first = slot.result.observation;
  slot.env->reset(seed, first);
  if (first.size() != obs_dim())
    throw std::logic_error("VectorEnv: env " + std::to_string(env_index) + " reset() wrote " +
                           std::to_string(first.size()) + " observation values, expected " +
                           std::to_string(obs_dim()));
  std::copy(first.begin(), first.end(), observations_.begin() + env_index * obs_dim());
  slot.recorder.begin(seed, first);
}

void VectorEnv::reset() {
  finished_.clear();
  for (auto& slot : slots_) slot.episode_index = 0;
  pool_.parallel_for(slots_.size(), [this](std::size_t i) { begin_episode(i); });
}

void VectorEnv::advance(std::size_t env_index, const float* action) {
  Slot& slot = slots_[env_index];
  step_clipped(*slot.env, action, slot.applied_action, slot.result);
  slot.recorder.record(slot.applied_action, slot.result);
  slot.episode_ended = slot.result.terminated || slot.result.truncated;
  if (!slot.episode_ended) {
    std::copy(slot.result.observation.begin(), slot.result.observation.end(),
              observations_.begin() + env_index * obs_dim());
    return;
  }
  slot.finished = slot.recorder.take();
  ++slot.episode_index;
  // Reset into a scratch observation so last_result() keeps the final observation.
  StepResult final_result = std::move(slot.result);
  begin_episode(env_index);
  slot.result = std::move(final_result);
}

void VectorEnv::step(const std::vector<float>& actions) {
  if (actions.size() != num_envs() * act_dim())
    throw std::invalid_argument(
        "VectorEnv::step: actions: expected " + std::to_string(num_envs() * act_dim()) +
        " values (num_envs " + std::to_string(num_envs()) + " x act_dim " +
        std::to_string(act_dim()) + "), got " + std::to_string(actions.size()));
  pool_.parallel_for(slots_.size(),
                     [&](std::size_t i) { advance(i, actions.data() + i * act_dim()); });
  finished_.clear();
  for (auto& slot : slots_)
    if (slot.episode_ended) finished_.push_back(std::move(slot.finished));
  if (hook_)
    for (const auto& trajectory : finished_) hook_(trajectory);
}

VectorEnv::State VectorEnv::state() const {
  State state;
  for (const auto& slot : slots_) {
    state.episode_index.push_back(slot.episode_index);
    state.episode_actions.push_back(slot.recorder.trajectory().actions);
  }
  return state;
}

void VectorEnv::restore(const State& state) {
  if (state.episode_index.size() != num_envs() || state.episode_actions.size() != num_envs())
    throw std::invalid_argument("VectorEnv::restore: state is for " +
                                std::to_string(state.episode_index.size()) + " envs, runner has " +
                                std::to_string(num_envs()));
  for (std::size_t i = 0; i < num_envs(); ++i)
    if (state.episode_actions[i].size() % act_dim() != 0)
      throw std::invalid_argument("VectorEnv::restore: env " + std::to_string(i) + " has " +
                                  std::to_string(state.episode_actions[i].size()) +
                                  " action values, not a multiple of act_dim " +
                                  std::to_string(act_dim()));
  finished_.clear();
  pool_.parallel_for(slots_.size(), [&](std::size_t i) {
    Slot& slot = slots_[i];
    slot.episode_index = state.episode_index[i];
    begin_episode(i);
    const std::vector<float>& actions = state.episode_actions[i];
    for (std::size_t t = 0; t * act_dim() < actions.size(); ++t) {
      advance(i, actions.data() + t * act_dim());
      if (slot.episode_ended)
        throw std::invalid_argument("VectorEnv::restore: env " + std::to_string(i) +
                                    " ended its episode while replaying step " + std::to_string(t) +
                                    "; the env is not deterministic");
    }
  });
}

}  // namespace ppo
