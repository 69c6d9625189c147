#include "ddpm_policy/checkpoint.hpp"

#include <stdexcept>
#include <utility>

#include "ddpm_policy/config_fields.hpp"
#include "ddpm_policy/diffusion_planner.hpp"
#include "prefixed_entries.hpp"

namespace ddpm_policy {
namespace {

using detail::put_prefixed;
using detail::read_counter;
using detail::take_prefixed;

constexpr const char* kFormat = "ddpm_policy.checkpoint.v2";  // v2: EMA step, generators

std::shared_ptr<DiffusionTransformer> read_model(const nn_core::StateDict& tensors,
                                                 const std::string& prefix, const Config& config,
                                                 const std::string& path) {
  nn_core::Generator unused_init(0);
  auto model = std::make_shared<DiffusionTransformer>(config, unused_init);
  try {
    model->load_state_dict(take_prefixed(prefix, tensors));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": " + prefix + "* weights: " + error.what());
  }
  return model;
}

}  // namespace

nn_core::Checkpoint load_safetensors_of_format(const std::string& path, const std::string& format) {
  nn_core::Checkpoint file = nn_core::load_safetensors(path);
  const auto found = file.metadata.find("format");
  if (found == file.metadata.end() || found->second != format) {
    throw std::invalid_argument(path + ": metadata format must be " + format + " (got " +
                                (found == file.metadata.end() ? "none" : found->second) + ")");
  }
  return file;
}

void save_checkpoint(const std::string& path, const TrainingState& state) {
  if (!state.model || !state.ema_model || state.ema_state.tensors.empty()) {
    throw std::invalid_argument("save_checkpoint " + path +
                                ": model, ema_model and ema_state must be set");
  }
  nn_core::Checkpoint file;
  put_prefixed("model.", state.model->state_dict(), file.tensors);
  put_prefixed("ema.", state.ema_state.tensors, file.tensors);
  put_prefixed("optimizer.", state.optimizer_state.tensors, file.tensors);
  put_normalizer_tensors(state.normalizer, file.tensors);
  file.metadata = config_to_metadata(state.config);
  put_prefixed("optimizer.", state.optimizer_state.metadata, file.metadata);
  put_prefixed("ema.", state.ema_state.metadata, file.metadata);
  put_prefixed("model.", state.model->extra_state(), file.metadata);
  file.metadata["format"] = kFormat;
  file.metadata["train.epoch"] = std::to_string(state.epoch);
  file.metadata["train.step"] = std::to_string(state.step);
  nn_core::save_safetensors(path, file);
}

TrainingState load_checkpoint(const std::string& path) {
  const nn_core::Checkpoint file = load_safetensors_of_format(path, kFormat);
  TrainingState state;
  state.config = config_from_metadata(file.metadata, path);
  state.normalizer =
      read_normalizer_tensors(file.tensors, state.config.obs_dim, state.config.action_dim, path);
  state.model = read_model(file.tensors, "model.", state.config, path);
  try {
    state.model->load_extra_state(take_prefixed("model.", file.metadata));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": model.* generator metadata: " + error.what());
  }
  state.ema_model = read_model(file.tensors, "ema.", state.config, path);
  state.ema_state = {take_prefixed("ema.", file.tensors), take_prefixed("ema.", file.metadata)};
  try {
    nn_core::EMAModel(*state.ema_model).load_state_dict(state.ema_state);  // validates the step
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": ema.* state: " + error.what());
  }
  state.optimizer_state.tensors = take_prefixed("optimizer.", file.tensors);
  state.optimizer_state.metadata = take_prefixed("optimizer.", file.metadata);
  state.epoch = read_counter<int>(file.metadata, "train.epoch", path);
  state.step = read_counter<int64_t>(file.metadata, "train.step", path);
  return state;
}

std::unique_ptr<RecedingHorizonExecutor> load_policy(
    const std::string& path, const std::optional<SamplerSettings>& sampler) {
  TrainingState state = load_checkpoint(path);
  Config& config = state.config;
  float noise_scale = 1.0f;
  if (sampler) {
    config.sampler = sampler->sampler;
    config.inference_steps = sampler->inference_steps;
    config.validate(path + ": sampler settings");
    noise_scale = sampler->noise_scale;
  }
  auto planner = std::make_shared<DiffusionPlanner>(
      config, state.normalizer, std::make_shared<TransformerNoisePredictor>(state.ema_model),
      noise_scale);
  return std::make_unique<RecedingHorizonExecutor>(
      planner, ExecutionHorizon{config.obs_steps, config.horizon, config.action_steps});
}

}  // namespace ddpm_policy
