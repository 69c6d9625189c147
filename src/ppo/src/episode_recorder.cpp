#include "ppo/episode_recorder.hpp"

namespace ppo {

EpisodeRecorder::EpisodeRecorder(std::size_t env_index, std::size_t obs_dim, std::size_t act_dim,
                                 bool keep_observations)
    : keep_observations_(keep_observations) {
  trajectory_.env_index = env_index;
  trajectory_.obs_dim = obs_dim;
  trajectory_.act_dim = act_dim;
}

void EpisodeRecorder::begin(std::uint64_t seed, const std::vector<float>& first_observation) {
  const std::size_t env_index = trajectory_.env_index;
  const std::size_t obs_dim = trajectory_.obs_dim;
  const std::size_t act_dim = trajectory_.act_dim;
  trajectory_ = Trajectory{};
  trajectory_.seed = seed;
  trajectory_.env_index = env_index;
  trajectory_.obs_dim = obs_dim;
  trajectory_.act_dim = act_dim;
  current_observation_ = first_observation;
}

void EpisodeRecorder::record(const std::vector<float>& applied_action, const StepResult& result) {
  if (keep_observations_)
    trajectory_.observations.insert(trajectory_.observations.end(), current_observation_.begin(),
                                    current_observation_.end());
  trajectory_.actions.insert(trajectory_.actions.end(), applied_action.begin(),
                             applied_action.end());
  trajectory_.rewards.push_back(static_cast<float>(result.reward));
  trajectory_.episode_return += result.reward;
  current_observation_ = result.observation;
  if (result.terminated || result.truncated) {
    trajectory_.terminated = result.terminated;
    trajectory_.truncated = result.truncated;
    trajectory_.final_observation = result.observation;
    const auto success = result.info.get("success");
    trajectory_.has_success = success.has_value();
    trajectory_.success = success.has_value() && *success != 0.0;
    trajectory_.final_info = result.info.entries();
  }
}

}  // namespace ppo
