#pragma once
// Offline training of the diffusion policy (DP train_diffusion_transformer_lowdim_workspace):
// fit the normalisers, cut windows, then epochs x shuffled batches of epsilon-prediction MSE with
// AdamW, cosine LR with warmup and an EMA of the weights; log, checkpoint, resume.
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "ddpm_policy/checkpoint.hpp"
#include "ddpm_policy/config.hpp"
#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/trajectory.hpp"

namespace ddpm_policy {

struct TrainRequest {
  Config config;  ///< obs_dim and action_dim must match the data, or be 0 to take them from it
  std::vector<Trajectory> trajectories;  ///< raw (unnormalised) episodes
  /// Where checkpoint.safetensors and loss.csv go; empty keeps everything in memory.
  std::string output_dir;
  bool resume = false;  ///< continue from output_dir/checkpoint.safetensors when it exists
  /// Stop (as if interrupted) once this many epochs are complete; -1 runs to config.epochs.
  int stop_after_epoch = -1;
  std::ostream* progress = nullptr;  ///< progress lines; null is silent
};

struct TrainResult {
  TrainingState state;              ///< final weights, EMA, normalisers, counters
  std::vector<float> epoch_losses;  ///< mean training loss of each epoch run by this call
  int first_epoch = 0;              ///< epoch this call started at (> 0 after a resume)
};

/// Training produced a non-finite loss.
class Diverged : public std::runtime_error {
 public:
  Diverged(int64_t step, float loss);
  int64_t step;
  float loss;
};

/// The config's EMA fields as nn_core::EMAModel options (DP EMAModel.get_decay:
/// s = updates - update_after_step - 1; 0 if s <= 0, else clamp(1 - (1 + s / inv_gamma)^-power)).
nn_core::EMAOptions ema_options(const Config& config);

/// One optimiser step on a batch of normalised windows, obs (B*To, Do) and actions (B*Tp, Da):
/// draws t ~ U{0..K-1} and eps ~ N(0, I), forms x_t, and runs forward, epsilon-MSE, backward and
/// the optimiser at its current learning rate. Returns the loss (before the step).
float train_step(DiffusionTransformer& model, nn_core::Optimizer& optimizer,
                 const NoiseSchedule& schedule, const RowMatrix& obs, const RowMatrix& actions,
                 nn_core::Generator& generator);

/// Runs the training loop. Deterministic given config.seed: batch order, diffusion steps and
/// noise are drawn from a generator derived from (seed, epoch), and the checkpoint keeps the
/// optimiser moments, the EMA with its update count and the dropout generators, so a run resumed
/// at an epoch boundary is bit-identical to an uninterrupted one. Throws std::invalid_argument
/// on bad input, Diverged on a non-finite loss.
TrainResult train(const TrainRequest& request);

}  // namespace ddpm_policy
