#include "ddpm_policy/diffusion_planner.hpp"

#include <stdexcept>
#include <string>

namespace ddpm_policy {

DiffusionPlanner::DiffusionPlanner(const Config& config, PolicyNormalizer normalizer,
                                   std::shared_ptr<NoisePredictor> predictor, float noise_scale)
    : config_(config),
      normalizer_(std::move(normalizer)),
      predictor_(std::move(predictor)),
      schedule_(NoiseSchedule::from_config(config)) {
  config_.validate("DiffusionPlanner");
  if (!predictor_) throw std::invalid_argument("DiffusionPlanner: predictor is null");
  require_noise_scale(noise_scale, "DiffusionPlanner");
  if (normalizer_.obs.dim() != config_.obs_dim || normalizer_.action.dim() != config_.action_dim) {
    throw std::invalid_argument(
        "DiffusionPlanner: normalisers have " + std::to_string(normalizer_.obs.dim()) +
        " obs and " + std::to_string(normalizer_.action.dim()) +
        " action features, config expects " + std::to_string(config_.obs_dim) + " and " +
        std::to_string(config_.action_dim));
  }
  request_.batch = 1;
  request_.horizon = config_.horizon;
  request_.action_dim = config_.action_dim;
  request_.kind = config_.sampler;
  request_.inference_steps = config_.inference_steps;
  request_.clip_sample = config_.clip_sample;
  request_.noise_scale = noise_scale;
}

RowMatrix DiffusionPlanner::plan(const RowMatrix& obs_history, Rng& rng) {
  if (obs_history.rows() != config_.obs_steps || obs_history.cols() != config_.obs_dim) {
    throw std::invalid_argument(
        "DiffusionPlanner::plan: obs_history is (" + std::to_string(obs_history.rows()) + ", " +
        std::to_string(obs_history.cols()) + "), expected (" + std::to_string(config_.obs_steps) +
        ", " + std::to_string(config_.obs_dim) + ")");
  }
  const RowMatrix cond = normalizer_.obs.normalize(obs_history);
  return normalizer_.action.unnormalize(sample(schedule_, *predictor_, cond, request_, rng));
}

}  // namespace ddpm_policy
