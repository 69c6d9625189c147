#include "ppo/policy.hpp"

#include <nn_core/autograd.hpp>
#include <nn_core/distributions.hpp>
#include <nn_core/safetensors.hpp>
#include <stdexcept>

#include "metadata_codec.hpp"
#include "ppo/seeding.hpp"

namespace ppo {
namespace {
const std::string kTensorPrefix = "policy.";
const std::string kConfigKey = "policy.config";
const std::string kSizesKey = "policy.sizes";
const std::string kNormalizerKey = "policy.obs_normalizer.";
}  // namespace

Policy::Policy(const Config& config, std::int64_t obs_dim, std::int64_t act_dim)
    : config_(config),
      network_(
          std::make_shared<ActorCritic>(ActorCriticOptions::from_config(config, obs_dim, act_dim),
                                        stream_seed(config.seed, SeedStream::kNetworkInit))),
      normalizer_(static_cast<std::size_t>(obs_dim), config.normalize_observation,
                  config.observation_clip) {}

void Policy::act(const float* raw_observations, std::size_t rows, ActionMode mode,
                 nn_core::Generator& generator, std::vector<float>& actions) {
  const auto obs_dim = static_cast<std::size_t>(this->obs_dim());
  const auto act_dim = static_cast<std::size_t>(this->act_dim());
  normalized_.resize(rows * obs_dim);
  normalizer_.normalize(raw_observations, rows, normalized_.data());
  nn_core::NoGradGuard no_grad;
  const nn_core::Tensor mean = network_->action_mean(nn_core::Tensor::from_vector(
      nn_core::Shape({static_cast<std::int64_t>(rows), this->obs_dim()}), normalized_));
  const nn_core::Tensor action =
      mode == ActionMode::kDeterministic
          ? mean
          : nn_core::DiagGaussian(mean, network_->log_std()).sample(generator);
  actions.assign(action.data(), action.data() + rows * act_dim);
}

void Policy::write_to(nn_core::Checkpoint& checkpoint) const {
  for (const auto& [name, tensor] : network_->state_dict())
    checkpoint.tensors[kTensorPrefix + name] = tensor;
  checkpoint.metadata[kConfigKey] = to_yaml(config_);
  checkpoint.metadata[kSizesKey] = detail::encode_integers(
      {static_cast<std::uint64_t>(obs_dim()), static_cast<std::uint64_t>(act_dim())});
  const RunningMeanStd& stats = normalizer_.stats();
  checkpoint.metadata[kNormalizerKey + "mean"] = detail::encode_doubles(stats.mean());
  checkpoint.metadata[kNormalizerKey + "var"] = detail::encode_doubles(stats.var());
  checkpoint.metadata[kNormalizerKey + "count"] = detail::encode_doubles({stats.count()});
}

Policy Policy::read_from(const nn_core::Checkpoint& checkpoint, const std::string& source) {
  const Config config = parse_config(
      detail::require_metadata(checkpoint.metadata, kConfigKey, source), source + " " + kConfigKey);
  const std::vector<std::uint64_t> sizes =
      detail::decode_integers(checkpoint.metadata, kSizesKey, source);
  if (sizes.size() != 2)
    throw std::invalid_argument(source + ": metadata " + kSizesKey +
                                " must hold obs_dim and act_dim");
  Policy policy(config, static_cast<std::int64_t>(sizes[0]), static_cast<std::int64_t>(sizes[1]));
  nn_core::StateDict network_state;
  for (const auto& [name, tensor] : checkpoint.tensors)
    if (name.compare(0, kTensorPrefix.size(), kTensorPrefix) == 0)
      network_state[name.substr(kTensorPrefix.size())] = tensor;
  try {
    policy.network_->load_state_dict(network_state);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": policy tensors: " + e.what());
  }
  const std::vector<double> count =
      detail::decode_doubles(checkpoint.metadata, kNormalizerKey + "count", source);
  if (count.size() != 1)
    throw std::invalid_argument(source + ": metadata " + kNormalizerKey +
                                "count must hold 1 value");
  try {
    policy.normalizer_.stats().set(
        detail::decode_doubles(checkpoint.metadata, kNormalizerKey + "mean", source),
        detail::decode_doubles(checkpoint.metadata, kNormalizerKey + "var", source), count[0]);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": observation normaliser: " + e.what());
  }
  return policy;
}

Policy Policy::load(const std::string& path) {
  return read_from(nn_core::load_safetensors(path), path);
}

void Policy::save(const std::string& path) const {
  nn_core::Checkpoint checkpoint;
  write_to(checkpoint);
  nn_core::save_safetensors(path, checkpoint);
}

}  // namespace ppo
