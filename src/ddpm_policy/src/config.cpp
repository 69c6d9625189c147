#include "ddpm_policy/config.hpp"

#include "require_field.hpp"

namespace ddpm_policy {

using detail::require_field;

void Config::validate(const std::string& where) const {
  require_field(obs_dim > 0, where, "obs_dim", "> 0", obs_dim);
  require_field(action_dim > 0, where, "action_dim", "> 0", action_dim);
  require_field(obs_steps >= 1, where, "obs_steps", ">= 1", obs_steps);
  require_field(horizon >= 1, where, "horizon", ">= 1", horizon);
  require_field(action_steps >= 1, where, "action_steps", ">= 1", action_steps);
  require_field(obs_steps - 1 + action_steps <= horizon, where, "action_steps",
                "<= horizon - obs_steps + 1 = " + std::to_string(horizon - obs_steps + 1),
                action_steps);
  require_field(n_layer >= 1, where, "n_layer", ">= 1", n_layer);
  require_field(n_head >= 1, where, "n_head", ">= 1", n_head);
  require_field(n_emb >= 4 && n_emb % 2 == 0, where, "n_emb", "even and >= 4", n_emb);
  require_field(n_emb % n_head == 0, where, "n_emb",
                "a multiple of n_head = " + std::to_string(n_head), n_emb);
  require_field(p_drop_emb >= 0.0f && p_drop_emb < 1.0f, where, "p_drop_emb", "in [0, 1)",
                p_drop_emb);
  require_field(p_drop_attn >= 0.0f && p_drop_attn < 1.0f, where, "p_drop_attn", "in [0, 1)",
                p_drop_attn);
  require_field(train_timesteps >= 2, where, "train_timesteps", ">= 2", train_timesteps);
  if (beta_schedule == BetaSchedule::kLinear) {
    require_field(beta_start > 0.0 && beta_start < 1.0, where, "beta_start", "in (0, 1)",
                  beta_start);
    require_field(beta_end >= beta_start && beta_end < 1.0, where, "beta_end", "in [beta_start, 1)",
                  beta_end);
  }
  if (sampler == SamplerKind::kDdpm) {
    require_field(inference_steps == train_timesteps, where, "inference_steps",
                  "train_timesteps = " + std::to_string(train_timesteps) + " for the DDPM sampler",
                  inference_steps);
  } else {
    require_field(
        inference_steps >= 1 && inference_steps <= train_timesteps, where, "inference_steps",
        "in [1, train_timesteps = " + std::to_string(train_timesteps) + "]", inference_steps);
  }
  require_field(learning_rate > 0.0f, where, "learning_rate", "> 0", learning_rate);
  require_field(adam_beta1 >= 0.0f && adam_beta1 < 1.0f, where, "adam_beta1", "in [0, 1)",
                adam_beta1);
  require_field(adam_beta2 >= 0.0f && adam_beta2 < 1.0f, where, "adam_beta2", "in [0, 1)",
                adam_beta2);
  require_field(adam_eps > 0.0f, where, "adam_eps", "> 0", adam_eps);
  require_field(weight_decay >= 0.0f, where, "weight_decay", ">= 0", weight_decay);
  require_field(warmup_steps >= 0, where, "warmup_steps", ">= 0", warmup_steps);
  require_field(batch_size >= 1, where, "batch_size", ">= 1", batch_size);
  require_field(epochs >= 1, where, "epochs", ">= 1", epochs);
  require_field(ema_power > 0.0f, where, "ema_power", "> 0", ema_power);
  require_field(ema_inv_gamma > 0.0f, where, "ema_inv_gamma", "> 0", ema_inv_gamma);
  require_field(ema_min_decay >= 0.0f && ema_min_decay <= 1.0f, where, "ema_min_decay", "in [0, 1]",
                ema_min_decay);
  require_field(ema_max_decay >= ema_min_decay && ema_max_decay <= 1.0f, where, "ema_max_decay",
                "in [ema_min_decay, 1]", ema_max_decay);
  require_field(ema_update_after_step >= 0, where, "ema_update_after_step", ">= 0",
                ema_update_after_step);
  require_field(log_every_steps >= 1, where, "log_every_steps", ">= 1", log_every_steps);
  require_field(checkpoint_every_epochs >= 1, where, "checkpoint_every_epochs", ">= 1",
                checkpoint_every_epochs);
}

}  // namespace ddpm_policy
