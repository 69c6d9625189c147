#pragma once
// Reverse-process samplers (DDPM ancestral, DDIM deterministic) over any noise predictor,
// following diffusers 0.11.1 DDPMScheduler.step / DDIMScheduler.step with epsilon prediction.
#include <string>
#include <vector>

#include "ddpm_policy/config.hpp"
#include "ddpm_policy/matrix.hpp"
#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/random.hpp"

namespace ddpm_policy {

/// Anything that predicts the noise in a noisy action sequence (the transformer, or a closed
/// form in tests).
class NoisePredictor {
 public:
  virtual ~NoisePredictor() = default;
  /// noisy_actions: (B*Tp, Da); cond: (B*To, Do), normalised observations; returns the predicted
  /// noise, (B*Tp, Da), for diffusion index `timestep` shared by the whole batch.
  virtual RowMatrix predict_noise(const RowMatrix& noisy_actions, int timestep,
                                  const RowMatrix& cond) = 0;
};

/// What to sample and how.
struct SampleRequest {
  int batch = 1;                          ///< B sequences
  int horizon = 16;                       ///< Tp steps each
  int action_dim = 0;                     ///< Da features per step
  SamplerKind kind = SamplerKind::kDdpm;  ///< DDPM (all K steps) or DDIM
  int inference_steps = 100;              ///< DDIM passes; DDPM always uses all K
  bool clip_sample = true;                ///< clip predicted x0 to [-1, 1]
  /// Multiplies x_T and DDPM's per-step noise (a sampling temperature): 1 samples the model's
  /// distribution, below 1 draws plans nearer its modes, 0 with DDIM gives one plan per
  /// observation. Must be finite and >= 0.
  float noise_scale = 1.0f;
};

/// Throws std::invalid_argument "WHERE: noise_scale must be finite and >= 0 (got X)" unless it is.
void require_noise_scale(float noise_scale, const std::string& where);

/// x0_hat = (x_t - sqrt(1 - abar[t]) eps) / sqrt(abar[t]), clipped to [-1, 1] when asked.
RowMatrix predict_original(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t,
                           const RowMatrix& x_t, bool clip_sample);

/// One DDPM step t -> t-1: the posterior mean of (x_t, x0_hat) plus fixed_small noise times
/// `noise_scale` (none at t = 0).
RowMatrix ddpm_step(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t,
                    const RowMatrix& x_t, bool clip_sample, Rng& rng, float noise_scale = 1.0f);

/// One deterministic DDIM step t -> prev_t (prev_t < 0 means the final step, abar_prev = 1):
/// sqrt(abar_prev) x0_hat + sqrt(1 - abar_prev) eps_hat.
RowMatrix ddim_step(const NoiseSchedule& schedule, const RowMatrix& eps_hat, int t, int prev_t,
                    const RowMatrix& x_t, bool clip_sample);

/// DDIM's visiting order: (i * (K / steps)) for i = steps-1 .. 0 (diffusers set_timesteps).
std::vector<int> ddim_timesteps(int num_train_timesteps, int inference_steps);

/// Draws x_T ~ N(0, noise_scale^2 I) of shape (B*Tp, Da) and denoises it with `predictor`; cond
/// is (B*To, Do). Returns x_0 in normalised action units. Throws std::invalid_argument for a bad
/// request.
RowMatrix sample(const NoiseSchedule& schedule, NoisePredictor& predictor, const RowMatrix& cond,
                 const SampleRequest& request, Rng& rng);

}  // namespace ddpm_policy
