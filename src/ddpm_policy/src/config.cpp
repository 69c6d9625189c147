#include "ddpm_policy/config.hpp"

#include <sstream>
#include <stdexcept>

namespace ddpm_policy {
namespace {

template <typename T>
void require(bool ok, const std::string& where, const char* field, const std::string& expected,
             T got) {
  if (ok) return;
  std::ostringstream message;
  message << where << ": " << field << " must be " << expected << " (got " << got << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace

void Config::validate(const std::string& where) const {
  require(obs_dim > 0, where, "obs_dim", "> 0", obs_dim);
  require(action_dim > 0, where, "action_dim", "> 0", action_dim);
  require(obs_steps >= 1, where, "obs_steps", ">= 1", obs_steps);
  require(horizon >= 1, where, "horizon", ">= 1", horizon);
  require(action_steps >= 1, where, "action_steps", ">= 1", action_steps);
  require(obs_steps - 1 + action_steps <= horizon, where, "action_steps",
          "<= horizon - obs_steps + 1 = " + std::to_string(horizon - obs_steps + 1), action_steps);
  require(n_layer >= 1, where, "n_layer", ">= 1", n_layer);
  require(n_head >= 1, where, "n_head", ">= 1", n_head);
  require(n_emb >= 4 && n_emb % 2 == 0, where, "n_emb", "even and >= 4", n_emb);
  require(n_emb % n_head == 0, where, "n_emb", "a multiple of n_head = " + std::to_string(n_head),
          n_emb);
  require(p_drop_emb >= 0.0f && p_drop_emb < 1.0f, where, "p_drop_emb", "in [0, 1)", p_drop_emb);
  require(p_drop_attn >= 0.0f && p_drop_attn < 1.0f, where, "p_drop_attn", "in [0, 1)",
          p_drop_attn);
  require(train_timesteps >= 2, where, "train_timesteps", ">= 2", train_timesteps);
  if (beta_schedule == BetaSchedule::kLinear) {
    require(beta_start > 0.0 && beta_start < 1.0, where, "beta_start", "in (0, 1)", beta_start);
    require(beta_end >= beta_start && beta_end < 1.0, where, "beta_end", "in [beta_start, 1)",
            beta_end);
  }
  if (sampler == SamplerKind::kDdpm) {
    require(inference_steps == train_timesteps, where, "inference_steps",
            "train_timesteps = " + std::to_string(train_timesteps) + " for the DDPM sampler",
            inference_steps);
  } else {
    require(inference_steps >= 1 && inference_steps <= train_timesteps, where, "inference_steps",
            "in [1, train_timesteps = " + std::to_string(train_timesteps) + "]", inference_steps);
  }
  require(learning_rate > 0.0f, where, "learning_rate", "> 0", learning_rate);
  require(adam_beta1 >= 0.0f && adam_beta1 < 1.0f, where, "adam_beta1", "in [0, 1)", adam_beta1);
  require(adam_beta2 >= 0.0f && adam_beta2 < 1.0f, where, "adam_beta2", "in [0, 1)", adam_beta2);
  require(adam_eps > 0.0f, where, "adam_eps", "> 0", adam_eps);
  require(weight_decay >= 0.0f, where, "weight_decay", ">= 0", weight_decay);
  require(warmup_steps >= 0, where, "warmup_steps", ">= 0", warmup_steps);
  require(batch_size >= 1, where, "batch_size", ">= 1", batch_size);
  require(epochs >= 1, where, "epochs", ">= 1", epochs);
  require(ema_power > 0.0f, where, "ema_power", "> 0", ema_power);
  require(ema_inv_gamma > 0.0f, where, "ema_inv_gamma", "> 0", ema_inv_gamma);
  require(ema_min_decay >= 0.0f && ema_min_decay <= 1.0f, where, "ema_min_decay", "in [0, 1]",
          ema_min_decay);
  require(ema_max_decay >= ema_min_decay && ema_max_decay <= 1.0f, where, "ema_max_decay",
          "in [ema_min_decay, 1]", ema_max_decay);
  require(ema_update_after_step >= 0, where, "ema_update_after_step", ">= 0",
          ema_update_after_step);
  require(log_every_steps >= 1, where, "log_every_steps", ">= 1", log_every_steps);
  require(checkpoint_every_epochs >= 1, where, "checkpoint_every_epochs", ">= 1",
          checkpoint_every_epochs);
}

}  // namespace ddpm_policy
