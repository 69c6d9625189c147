// Trainer::save_checkpoint and Trainer::load_checkpoint: one safetensors file per checkpoint.
#include <nn_core/safetensors.hpp>
#include <sstream>
#include <stdexcept>

#include "metadata_codec.hpp"
#include "ppo/trainer.hpp"

namespace ppo {
namespace {

const std::string kFormatKey = "format";
const std::string kFormat = "ppo-trainer-checkpoint-1";
const std::string kCountersKey = "trainer.counters";  // iteration, env_steps, episodes
const std::string kEpisodeIndexKey = "runner.episode_index";
const std::string kEpisodeLengthsKey = "runner.episode_lengths";
const std::string kActionsTensor = "runner.actions";  // (steps in progress, act_dim)
const std::string kOptimizerPrefix = "optimizer.";
const std::string kRewardPrefix = "reward_scaler.";

/// The first line where the two configs' YAML differs, ignoring num_threads.
std::string config_difference(Config a, Config b) {
  a.num_threads = b.num_threads;
  std::istringstream ya(to_yaml(a)), yb(to_yaml(b));
  std::string la, lb;
  while (std::getline(ya, la) && std::getline(yb, lb))
    if (la != lb) return "checkpoint has '" + la + "', this run has '" + lb + "'";
  return "";
}

}  // namespace

void Trainer::save_checkpoint(const std::string& path) const {
  nn_core::Checkpoint checkpoint;
  policy_.write_to(checkpoint);
  checkpoint.metadata[kFormatKey] = kFormat;
  checkpoint.metadata[kCountersKey] = detail::encode_integers(
      {static_cast<std::uint64_t>(iteration_), static_cast<std::uint64_t>(env_steps_),
       static_cast<std::uint64_t>(episodes_)});

  const nn_core::Checkpoint optimizer = optimizer_.state_dict();
  for (const auto& [name, tensor] : optimizer.tensors)
    checkpoint.tensors[kOptimizerPrefix + name] = tensor;
  for (const auto& [key, value] : optimizer.metadata)
    checkpoint.metadata[kOptimizerPrefix + key] = value;

  const RunningMeanStd& reward_stats = reward_scaler_.stats();
  checkpoint.metadata[kRewardPrefix + "mean"] = detail::encode_doubles(reward_stats.mean());
  checkpoint.metadata[kRewardPrefix + "var"] = detail::encode_doubles(reward_stats.var());
  checkpoint.metadata[kRewardPrefix + "count"] = detail::encode_doubles({reward_stats.count()});
  checkpoint.metadata[kRewardPrefix + "returns"] = detail::encode_doubles(reward_scaler_.returns());

  const VectorEnv::State runner = envs_.state();
  std::vector<std::uint64_t> lengths;
  std::vector<float> actions;
  for (const auto& episode_actions : runner.episode_actions) {
    lengths.push_back(episode_actions.size() / envs_.act_dim());
    actions.insert(actions.end(), episode_actions.begin(), episode_actions.end());
  }
  checkpoint.metadata[kEpisodeIndexKey] = detail::encode_integers(runner.episode_index);
  checkpoint.metadata[kEpisodeLengthsKey] = detail::encode_integers(lengths);
  if (!actions.empty())
    checkpoint.tensors[kActionsTensor] = nn_core::Tensor::from_vector(
        nn_core::Shape({static_cast<std::int64_t>(actions.size() / envs_.act_dim()),
                        static_cast<std::int64_t>(envs_.act_dim())}),
        actions);
  nn_core::save_safetensors(path, checkpoint);
}

void Trainer::load_checkpoint(const std::string& path) {
  const nn_core::Checkpoint checkpoint = nn_core::load_safetensors(path);
  const auto& metadata = checkpoint.metadata;
  if (detail::require_metadata(metadata, kFormatKey, path) != kFormat)
    throw std::invalid_argument(path + ": format is '" + metadata.at(kFormatKey) + "', expected '" +
                                kFormat + "'");
  Policy restored = Policy::read_from(checkpoint, path);
  const std::string difference = config_difference(restored.config(), config_);
  if (!difference.empty())
    throw std::invalid_argument(path + ": config differs from this run's: " + difference);
  if (restored.obs_dim() != policy_.obs_dim() || restored.act_dim() != policy_.act_dim())
    throw std::invalid_argument(
        path + ": policy is for obs_dim " + std::to_string(restored.obs_dim()) + ", act_dim " +
        std::to_string(restored.act_dim()) + " but the env has " +
        std::to_string(policy_.obs_dim()) + ", " + std::to_string(policy_.act_dim()));

  const std::vector<std::uint64_t> counters = detail::decode_integers(metadata, kCountersKey, path);
  const std::vector<std::uint64_t> episode_index =
      detail::decode_integers(metadata, kEpisodeIndexKey, path);
  const std::vector<std::uint64_t> lengths =
      detail::decode_integers(metadata, kEpisodeLengthsKey, path);
  if (counters.size() != 3 || episode_index.size() != envs_.num_envs() ||
      lengths.size() != envs_.num_envs())
    throw std::invalid_argument(path + ": counters or runner state do not match num_envs " +
                                std::to_string(envs_.num_envs()));
  VectorEnv::State runner;
  runner.episode_index = episode_index;
  std::size_t total_steps = 0;
  for (std::uint64_t length : lengths) total_steps += length;
  const auto actions_tensor = checkpoint.tensors.find(kActionsTensor);
  const std::size_t stored =
      actions_tensor == checkpoint.tensors.end() ? 0 : actions_tensor->second.numel();
  if (stored != total_steps * envs_.act_dim())
    throw std::invalid_argument(path + ": tensor " + kActionsTensor + " holds " +
                                std::to_string(stored) + " values, expected " +
                                std::to_string(total_steps * envs_.act_dim()));
  const float* action = stored > 0 ? actions_tensor->second.data() : nullptr;
  for (std::uint64_t length : lengths) {
    runner.episode_actions.emplace_back(action, action + length * envs_.act_dim());
    action += length * envs_.act_dim();
  }

  nn_core::Checkpoint optimizer;
  for (const auto& [name, tensor] : checkpoint.tensors)
    if (name.compare(0, kOptimizerPrefix.size(), kOptimizerPrefix) == 0)
      optimizer.tensors[name.substr(kOptimizerPrefix.size())] = tensor;
  for (const auto& [key, value] : metadata)
    if (key.compare(0, kOptimizerPrefix.size(), kOptimizerPrefix) == 0)
      optimizer.metadata[key.substr(kOptimizerPrefix.size())] = value;

  RunningMeanStd reward_stats(1);
  const std::vector<double> reward_count =
      detail::decode_doubles(metadata, kRewardPrefix + "count", path);
  if (reward_count.size() != 1)
    throw std::invalid_argument(path + ": metadata " + kRewardPrefix + "count must hold 1 value");
  reward_stats.set(detail::decode_doubles(metadata, kRewardPrefix + "mean", path),
                   detail::decode_doubles(metadata, kRewardPrefix + "var", path), reward_count[0]);

  std::vector<double> reward_returns =
      detail::decode_doubles(metadata, kRewardPrefix + "returns", path);
  if (reward_returns.size() != envs_.num_envs())
    throw std::invalid_argument(path + ": metadata " + kRewardPrefix + "returns holds " +
                                std::to_string(reward_returns.size()) + " values, expected " +
                                std::to_string(envs_.num_envs()));

  // Everything is parsed and checked (the optimiser checks its own state first); now change
  // this trainer.
  try {
    optimizer_.load_state_dict(optimizer);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": optimiser state: " + e.what());
  }
  policy_.network().load_state_dict(restored.network().state_dict());
  policy_.observation_normalizer().stats() = restored.observation_normalizer().stats();
  reward_scaler_.restore(reward_stats, std::move(reward_returns));
  iteration_ = static_cast<std::int64_t>(counters[0]);
  env_steps_ = static_cast<std::int64_t>(counters[1]);
  episodes_ = static_cast<std::int64_t>(counters[2]);
  envs_.restore(runner);
  normalize_current_observations();
  started_ = true;
}

}  // namespace ppo
