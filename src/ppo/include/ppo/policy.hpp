#pragma once
// The trained artefact: actor-critic networks plus the observation normaliser they expect, with
// stochastic and deterministic action modes. Loadable on its own from a training checkpoint.
#include <cstdint>
#include <memory>
#include <nn_core/generator.hpp>
#include <nn_core/state_dict.hpp>
#include <string>
#include <vector>

#include "ppo/actor_critic.hpp"
#include "ppo/config.hpp"
#include "ppo/observation_normalizer.hpp"

namespace ppo {

enum class ActionMode {
  kStochastic,     // mean + exp(log_std) * N(0, I), as during training
  kDeterministic,  // the mean action
};

class Policy {
 public:
  /// Fresh networks initialised from config.seed, and an empty normaliser.
  Policy(const Config& config, std::int64_t obs_dim, std::int64_t act_dim);

  /// Reads the policy part of a checkpoint written by Trainer::save_checkpoint or save().
  static Policy load(const std::string& path);

  const Config& config() const { return config_; }
  std::int64_t obs_dim() const { return network_->options().obs_dim; }
  std::int64_t act_dim() const { return network_->options().act_dim; }
  ActorCritic& network() { return *network_; }
  const ActorCritic& network() const { return *network_; }
  ObservationNormalizer& observation_normalizer() { return normalizer_; }
  const ObservationNormalizer& observation_normalizer() const { return normalizer_; }

  /// Actions (rows x act_dim, not clipped to the env's bounds) for raw observations
  /// (rows x obs_dim). The normaliser is applied, not updated. kStochastic draws its noise from
  /// `generator`; kDeterministic leaves it untouched.
  void act(const float* raw_observations, std::size_t rows, ActionMode mode,
           nn_core::Generator& generator, std::vector<float>& actions);

  /// Adds the policy to a checkpoint: tensors "policy.<parameter>" and metadata "policy.config"
  /// (YAML) and "policy.obs_normalizer.{mean,var,count}" (exact decimal float64).
  void write_to(nn_core::Checkpoint& checkpoint) const;
  /// Restores what write_to() stored; `source` names the file in error messages.
  static Policy read_from(const nn_core::Checkpoint& checkpoint, const std::string& source);
  /// Saves only the policy, in safetensors.
  void save(const std::string& path) const;

 private:
  Config config_;
  std::shared_ptr<ActorCritic> network_;
  ObservationNormalizer normalizer_;
  std::vector<float> normalized_;  // scratch of act()
};

}  // namespace ppo
