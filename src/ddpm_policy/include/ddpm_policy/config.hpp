#pragma once
// Every hyperparameter of the diffusion policy, with the reference's defaults.
// Sources: Diffusion Policy (Chi et al. 2023) train_diffusion_transformer_lowdim_*.yaml at 5ba07ac
// and diffusers 0.11.1 DDPMScheduler, as read in shared/reference/diffusion_policy_and_ppo.md part
// A.
#include <cstdint>
#include <string>

namespace ddpm_policy {

enum class BetaSchedule {
  kSquaredCosCapV2,  ///< cosine schedule of Improved DDPM, betas capped at 0.999
  kLinear,           ///< betas linear from beta_start to beta_end
};

enum class SamplerKind {
  kDdpm,  ///< ancestral sampling, fixed_small variance, one pass per training step
  kDdim,  ///< deterministic DDIM (eta 0) on a strided subsequence of the training steps
};

struct Config {
  // Data (set from the dataset; no default exists).
  int obs_dim = 0;     ///< Do, features per observation step
  int action_dim = 0;  ///< Da, features per action step

  // Horizons.
  int obs_steps = 2;     ///< To, observation steps the model is conditioned on (DP PushT)
  int horizon = 16;      ///< Tp, action steps predicted per plan (DP PushT)
  int action_steps = 8;  ///< Ta, action steps executed before replanning (DP PushT)

  // Noise model (TransformerForDiffusion).
  int n_layer = 8;           ///< decoder layers (DP low-dim configs)
  int n_head = 4;            ///< attention heads (DP low-dim configs)
  int n_emb = 256;           ///< token width (DP low-dim configs)
  float p_drop_emb = 0.0f;   ///< dropout on the input tokens (DP low-dim configs)
  float p_drop_attn = 0.3f;  ///< dropout inside decoder layers (DP default workspace)

  // Diffusion.
  int train_timesteps = 100;                                    ///< K (DP configs)
  BetaSchedule beta_schedule = BetaSchedule::kSquaredCosCapV2;  ///< DP configs
  double beta_start = 1e-4;                  ///< linear schedule only (DP configs list it)
  double beta_end = 0.02;                    ///< linear schedule only (DP configs list it)
  bool clip_sample = true;                   ///< clip predicted x0 to [-1, 1] (DP configs)
  SamplerKind sampler = SamplerKind::kDdpm;  ///< DP transformer configs use DDPMScheduler
  int inference_steps = 100;  ///< denoising passes per plan (DP configs); DDIM: any <= K

  // Optimisation.
  float learning_rate = 1e-4f;  ///< AdamW (DP configs)
  float adam_beta1 = 0.9f;      ///< AdamW (DP transformer configs)
  float adam_beta2 = 0.95f;     ///< AdamW (DP transformer configs)
  float adam_eps = 1e-8f;       ///< PyTorch AdamW default
  float weight_decay = 1e-3f;   ///< on weight matrices only (DP default workspace; PushT 1e-1)
  int warmup_steps = 1000;      ///< cosine schedule warmup (DP configs)
  int batch_size = 256;         ///< DP configs
  int epochs = 5000;            ///< DP default workspace
  std::uint64_t seed = 42;      ///< DP configs

  // EMA of the weights (DP EMAModel).
  float ema_power = 0.75f;        ///< DP configs
  float ema_inv_gamma = 1.0f;     ///< DP configs
  float ema_min_decay = 0.0f;     ///< DP configs
  float ema_max_decay = 0.9999f;  ///< DP configs
  int ema_update_after_step = 0;  ///< DP configs

  // Training bookkeeping (ours).
  int log_every_steps = 100;         ///< loss log and progress line period
  int checkpoint_every_epochs = 50;  ///< DP configs checkpoint every 50 epochs

  /// Index of the first executed action inside a plan: DP's oa_step_convention slices
  /// [To-1, To-1+Ta).
  int first_executed_action() const { return obs_steps - 1; }
  /// Padding the window dataset adds before an episode (DP: n_obs_steps - 1).
  int pad_before() const { return obs_steps - 1; }
  /// Padding the window dataset adds after an episode (DP: n_action_steps - 1).
  int pad_after() const { return action_steps - 1; }

  /// Throws std::invalid_argument naming the first field out of range, its expected range and
  /// its value. `where` prefixes the message (a file name, or "config").
  void validate(const std::string& where = "config") const;
};

}  // namespace ddpm_policy
