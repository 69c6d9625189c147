#include "ppo/evaluate.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ppo/episode_recorder.hpp"
#include "ppo/seeding.hpp"
#include "ppo/thread_pool.hpp"

namespace ppo {
namespace {

struct EvalSlot {
  EvalSlot(std::unique_ptr<Env> env_, EpisodeRecorder recorder_)
      : env(std::move(env_)), recorder(std::move(recorder_)) {}

  std::unique_ptr<Env> env;
  EpisodeRecorder recorder;
  std::size_t episode = 0;  // index into request.seeds; valid while active
  bool active = false;
  nn_core::Generator generator{0};
  std::vector<float> observation;  // (obs_dim) raw, what the next action sees
  std::vector<float> applied_action;
  StepResult result;
};

}  // namespace

double EvalReport::mean_return() const {
  double total = 0.0;
  for (const auto& e : episodes) total += e.episode_return;
  return episodes.empty() ? std::numeric_limits<double>::quiet_NaN() : total / episodes.size();
}

double EvalReport::mean_length() const {
  double total = 0.0;
  for (const auto& e : episodes) total += static_cast<double>(e.length);
  return episodes.empty() ? std::numeric_limits<double>::quiet_NaN() : total / episodes.size();
}

double EvalReport::success_rate() const {
  std::size_t reported = 0, successes = 0;
  for (const auto& e : episodes) {
    reported += e.has_success ? 1 : 0;
    successes += e.success ? 1 : 0;
  }
  return reported == 0 ? std::numeric_limits<double>::quiet_NaN()
                       : static_cast<double>(successes) / reported;
}

std::vector<std::uint64_t> seed_range(std::uint64_t first, std::size_t count) {
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t i = 0; i < count; ++i) seeds[i] = first + i;
  return seeds;
}

EvalReport evaluate(Policy& policy, const EnvFactory& make_env, const EvalRequest& request,
                    const TrajectoryHook& hook) {
  if (request.num_envs == 0)
    throw std::invalid_argument("evaluate: request.num_envs must be > 0 (got 0)");
  const auto obs_dim = static_cast<std::size_t>(policy.obs_dim());
  const auto act_dim = static_cast<std::size_t>(policy.act_dim());
  EvalReport report;
  report.episodes.resize(request.seeds.size());
  const std::size_t num_envs = std::min(request.num_envs, request.seeds.size());
  std::vector<EvalSlot> slots;
  for (std::size_t i = 0; i < num_envs; ++i) {
    std::unique_ptr<Env> env = make_env();
    if (env->observation_space().size() != obs_dim || env->action_space().size() != act_dim)
      throw std::invalid_argument(
          "evaluate: env has obs_dim " + std::to_string(env->observation_space().size()) +
          ", act_dim " + std::to_string(env->action_space().size()) + " but the policy has " +
          std::to_string(obs_dim) + ", " + std::to_string(act_dim));
    slots.emplace_back(std::move(env),
                       EpisodeRecorder(i, obs_dim, act_dim, static_cast<bool>(hook)));
  }
  std::size_t next_episode = 0;
  const auto begin_next = [&](EvalSlot& slot) {
    slot.active = next_episode < request.seeds.size();
    if (!slot.active) return;
    slot.episode = next_episode++;
    const std::uint64_t seed = request.seeds[slot.episode];
    slot.env->reset(seed, slot.observation);
    slot.recorder.begin(seed, slot.observation);
    slot.generator = nn_core::Generator(mix_seed(request.sampling_seed, seed));
  };
  for (auto& slot : slots) begin_next(slot);

  ThreadPool pool(std::min(request.num_threads, num_envs));
  std::vector<EvalSlot*> active;
  std::vector<float> observations, actions, row_actions;
  for (;;) {
    active.clear();
    for (auto& slot : slots)
      if (slot.active) active.push_back(&slot);
    if (active.empty()) break;
    observations.resize(active.size() * obs_dim);
    for (std::size_t k = 0; k < active.size(); ++k)
      std::copy(active[k]->observation.begin(), active[k]->observation.end(),
                observations.begin() + k * obs_dim);
    if (request.mode == ActionMode::kDeterministic) {
      policy.act(observations.data(), active.size(), request.mode, active[0]->generator, actions);
    } else {
      actions.resize(active.size() * act_dim);
      for (std::size_t k = 0; k < active.size(); ++k) {
        policy.act(observations.data() + k * obs_dim, 1, request.mode, active[k]->generator,
                   row_actions);
        std::copy(row_actions.begin(), row_actions.end(), actions.begin() + k * act_dim);
      }
    }
    pool.parallel_for(active.size(), [&](std::size_t k) {
      EvalSlot& slot = *active[k];
      step_clipped(*slot.env, actions.data() + k * act_dim, slot.applied_action, slot.result);
      slot.recorder.record(slot.applied_action, slot.result);
      slot.observation = slot.result.observation;
    });
    for (EvalSlot* slot : active) {
      if (!slot->result.terminated && !slot->result.truncated) continue;
      const Trajectory& trajectory = slot->recorder.trajectory();
      EvalEpisode& episode = report.episodes[slot->episode];
      episode.seed = trajectory.seed;
      episode.episode_return = trajectory.episode_return;
      episode.length = trajectory.length();
      episode.terminated = trajectory.terminated;
      episode.has_success = trajectory.has_success;
      episode.success = trajectory.success;
      if (hook) hook(trajectory);
      begin_next(*slot);
    }
  }
  return report;
}

}  // namespace ppo
