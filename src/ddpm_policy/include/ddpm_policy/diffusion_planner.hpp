#pragma once
// The diffusion policy's planning step (DP predict_action): normalise the observation history,
// denoise an action chunk from N(0, I) with the configured sampler, unnormalise it.
#include <memory>

#include "ddpm_policy/config.hpp"
#include "ddpm_policy/executor.hpp"
#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/normalizer.hpp"
#include "ddpm_policy/sampler.hpp"

namespace ddpm_policy {

class DiffusionPlanner : public ActionPlanner {
 public:
  /// Validates the config and that the normalisers have obs_dim and action_dim features;
  /// `noise_scale` is SampleRequest's (1: the model's distribution).
  DiffusionPlanner(const Config& config, PolicyNormalizer normalizer,
                   std::shared_ptr<NoisePredictor> predictor, float noise_scale = 1.0f);

  int obs_dim() const override { return config_.obs_dim; }
  int action_dim() const override { return config_.action_dim; }
  /// obs_history: (To, Do) raw observations; returns the (Tp, Da) raw action plan.
  RowMatrix plan(const RowMatrix& obs_history, Rng& rng) override;

  const Config& config() const { return config_; }
  const PolicyNormalizer& normalizer() const { return normalizer_; }

 private:
  Config config_;
  PolicyNormalizer normalizer_;
  std::shared_ptr<NoisePredictor> predictor_;
  NoiseSchedule schedule_;
  SampleRequest request_;
};

}  // namespace ddpm_policy
