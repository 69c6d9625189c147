#pragma once
// The baseline the diffusion policy is measured against: plain behaviour cloning with an MLP, as
// robomimic's BC. The current observation, min-max normalised like the diffusion policy's, goes
// through ReLU layers and a tanh to the normalised action; Adam minimises the MSE to the
// demonstrated actions. Same data, no diffusion, no action chunks, no history: it answers "is
// diffusion what helps?".
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "ddpm_policy/matrix.hpp"
#include "ddpm_policy/normalizer.hpp"
#include "ddpm_policy/trajectory.hpp"
#include "nn_core/sequential.hpp"

namespace ddpm_policy {

struct MlpBcConfig {
  int obs_dim = 0;                         ///< from the data
  int action_dim = 0;                      ///< from the data
  std::vector<int> hidden = {1024, 1024};  ///< robomimic BC actor_layer_dims
  float learning_rate = 1e-4f;             ///< Adam (robomimic BC)
  float weight_decay = 0.0f;               ///< Adam L2 (robomimic BC)
  int batch_size = 100;                    ///< robomimic
  int epochs = 50;                         ///< passes over every (observation, action) pair
  std::uint64_t seed = 0;                  ///< initialisation and batch order

  /// Throws std::invalid_argument "WHERE: FIELD must be ... (got ...)" for the first field out of
  /// range.
  void validate(const std::string& where = "config") const;
};

/// A trained MLP policy: deterministic, no state between steps.
class MlpBcPolicy {
 public:
  /// Throws std::invalid_argument if the network, normaliser and config disagree in size.
  MlpBcPolicy(MlpBcConfig config, PolicyNormalizer normalizer,
              std::shared_ptr<nn_core::Sequential> network);

  const MlpBcConfig& config() const { return config_; }
  const PolicyNormalizer& normalizer() const { return normalizer_; }
  nn_core::Sequential& network() { return *network_; }

  /// Raw observation (obs_dim) -> raw action (action_dim). Throws std::invalid_argument for a
  /// wrong size or a non-finite value.
  Eigen::VectorXf act(const Eigen::VectorXf& observation) const;

  /// One safetensors file: "model.<param>", the normaliser tensors, metadata "format" and
  /// "config.<field>". Written atomically.
  void save(const std::string& path) const;
  /// Throws std::invalid_argument starting with `path` for a corrupt file, a wrong format tag, a
  /// missing or malformed config entry, or missing or mis-shaped tensors.
  static MlpBcPolicy load(const std::string& path);

 private:
  MlpBcConfig config_;
  PolicyNormalizer normalizer_;
  std::shared_ptr<nn_core::Sequential> network_;
};

/// The network: Linear layers with ReLU between them (nn_core::make_mlp) and a final Tanh.
std::shared_ptr<nn_core::Sequential> make_mlp_bc_network(const MlpBcConfig& config,
                                                         nn_core::Generator& generator);

struct MlpBcTrainRequest {
  MlpBcConfig config;  ///< obs_dim and action_dim must match the data, or be 0 to take them
  std::vector<Trajectory> trajectories;  ///< raw (unnormalised) episodes
  std::ostream* progress = nullptr;      ///< one line per epoch; null is silent
  /// Written (atomically) after every epoch, and continued from when it exists: a training
  /// resumed there ends with the same weights as one never interrupted. Empty keeps everything
  /// in memory.
  std::string checkpoint_path;
  int stop_after_epoch = 0;  ///< > 0: return once this many epochs are completed in all
};

struct MlpBcTrainResult {
  MlpBcPolicy policy;
  /// Mean MSE of each completed epoch (those before a resume included), in normalised action
  /// units; fewer than config.epochs only after stop_after_epoch.
  std::vector<float> epoch_losses;
  int first_epoch = 0;  ///< epochs completed before this call (> 0 after a resume)
};

/// Fits the normalisers on the data, then runs `epochs` passes of shuffled minibatches. A pure
/// function of the request: the same config, seed and data give the same weights, interrupted
/// and resumed or not. Throws std::invalid_argument for bad input or a checkpoint of another
/// training (naming the file and the entry that differs), std::runtime_error naming the epoch for
/// a non-finite loss.
MlpBcTrainResult train_mlp_bc(const MlpBcTrainRequest& request);

}  // namespace ddpm_policy
