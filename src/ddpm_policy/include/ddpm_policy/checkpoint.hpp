#pragma once
// One safetensors file holds a whole training state: config (metadata), normalisers, model and
// EMA weights, optimiser moments and the epoch/step reached. The policy uses the EMA weights.
//
// Tensor names: "model.<param>", "ema.<param>", "optimizer.<state>",
// "normalizer.{obs,action}.{scale,offset}". Metadata: "format", "config.<field>",
// "train.epoch", "train.step", "optimizer.<entry>", "ema.optimization_step" and
// "model.<generator>" (the training model's dropout generators, Module::extra_state), so a
// resumed run continues bit-identically, dropout included.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ddpm_policy/config.hpp"
#include "ddpm_policy/diffusion_transformer.hpp"
#include "ddpm_policy/executor.hpp"
#include "ddpm_policy/normalizer.hpp"
#include "nn_core/nn_core.hpp"

namespace ddpm_policy {

/// Everything a checkpoint stores.
struct TrainingState {
  Config config;
  PolicyNormalizer normalizer;
  std::shared_ptr<DiffusionTransformer> model;
  std::shared_ptr<DiffusionTransformer> ema_model;  ///< the averaged weights the policy runs
  /// nn_core::EMAModel::state_dict(): the averaged weights (the values of ema_model) and the
  /// update count the average restarts at.
  nn_core::Checkpoint ema_state;
  nn_core::Checkpoint optimizer_state;  ///< Optimizer::state_dict(); may be empty
  int epoch = 0;                        ///< epochs completed
  int64_t step = 0;                     ///< optimiser steps taken
};

/// Reads a safetensors file (nn_core's checks) whose metadata "format" is `format`. Throws
/// std::invalid_argument starting with `path` otherwise.
nn_core::Checkpoint load_safetensors_of_format(const std::string& path, const std::string& format);

/// Writes `state` to `path` atomically (temp file + rename). Throws std::invalid_argument if
/// model, ema_model or ema_state is missing.
void save_checkpoint(const std::string& path, const TrainingState& state);

/// Reads and validates a checkpoint. Throws std::invalid_argument starting with `path` for a
/// corrupt file (nn_core's safetensors checks), a wrong format tag, a missing or mis-shaped
/// tensor, missing or malformed EMA or generator state, or an invalid config.
TrainingState load_checkpoint(const std::string& path);

/// How a deployed policy samples: chosen at deployment, independent of training.
struct SamplerSettings {
  SamplerKind sampler = SamplerKind::kDdpm;
  int inference_steps = 100;  ///< denoising passes per plan
  float noise_scale = 1.0f;   ///< SampleRequest::noise_scale (1: the model's distribution)
};

/// The deployable policy from a checkpoint: the EMA model behind the configured sampler (or
/// `sampler`, e.g. DDIM-10 for a policy trained with DDPM-100 in its config), inside the
/// receding-horizon executor. Call reset(seed) then act(observation) each control step. Throws
/// std::invalid_argument as load_checkpoint, or for sampler settings the schedule cannot take.
std::unique_ptr<RecedingHorizonExecutor> load_policy(
    const std::string& path, const std::optional<SamplerSettings>& sampler = std::nullopt);

}  // namespace ddpm_policy
