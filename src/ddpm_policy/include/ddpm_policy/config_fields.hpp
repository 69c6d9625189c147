#pragma once
// The one list of Config's fields with their names and help texts: checkpoint metadata and the
// command-line flags of ddpm_train are both generated from it.
#include <map>
#include <string>

#include "ddpm_policy/config.hpp"

namespace ddpm_policy {

/// Calls visit(name, field, help) for every field of `config`, in declaration order. Works for a
/// const Config (read) and a mutable one (write).
template <class C, class Visitor>
void visit_config_fields(C& config, Visitor&& visit) {
  visit("obs_dim", config.obs_dim, "observation features per step (Do)");
  visit("action_dim", config.action_dim, "action features per step (Da)");
  visit("obs_steps", config.obs_steps, "observation steps the model sees (To)");
  visit("horizon", config.horizon, "action steps predicted per plan (Tp)");
  visit("action_steps", config.action_steps, "action steps executed before replanning (Ta)");
  visit("n_layer", config.n_layer, "transformer decoder layers");
  visit("n_head", config.n_head, "attention heads");
  visit("n_emb", config.n_emb, "token width");
  visit("p_drop_emb", config.p_drop_emb, "dropout on input tokens");
  visit("p_drop_attn", config.p_drop_attn, "dropout inside decoder layers");
  visit("train_timesteps", config.train_timesteps, "diffusion steps K");
  visit("beta_schedule", config.beta_schedule, "squaredcos_cap_v2 or linear");
  visit("beta_start", config.beta_start, "first beta of the linear schedule");
  visit("beta_end", config.beta_end, "last beta of the linear schedule");
  visit("clip_sample", config.clip_sample, "clip predicted x0 to [-1, 1] while sampling");
  visit("sampler", config.sampler, "ddpm or ddim");
  visit("inference_steps", config.inference_steps, "denoising passes per plan (ddpm: K)");
  visit("learning_rate", config.learning_rate, "AdamW learning rate");
  visit("adam_beta1", config.adam_beta1, "AdamW beta1");
  visit("adam_beta2", config.adam_beta2, "AdamW beta2");
  visit("adam_eps", config.adam_eps, "AdamW epsilon");
  visit("weight_decay", config.weight_decay, "AdamW weight decay on weight matrices");
  visit("warmup_steps", config.warmup_steps, "linear LR warmup steps before the cosine decay");
  visit("batch_size", config.batch_size, "windows per optimiser step");
  visit("epochs", config.epochs, "passes over the window dataset");
  visit("seed", config.seed, "seed of initialisation, batches, noise and dropout");
  visit("ema_power", config.ema_power, "EMA decay power");
  visit("ema_inv_gamma", config.ema_inv_gamma, "EMA inverse gamma");
  visit("ema_min_decay", config.ema_min_decay, "EMA minimum decay");
  visit("ema_max_decay", config.ema_max_decay, "EMA maximum decay");
  visit("ema_update_after_step", config.ema_update_after_step, "EMA warm-up updates");
  visit("log_every_steps", config.log_every_steps, "optimiser steps between log lines");
  visit("checkpoint_every_epochs", config.checkpoint_every_epochs, "epochs between checkpoints");
}

/// Names of the enum values as written in files and on the command line.
const std::map<std::string, BetaSchedule>& beta_schedule_names();
const std::map<std::string, SamplerKind>& sampler_names();

/// "config.<field>" -> value text for every field.
std::map<std::string, std::string> config_to_metadata(const Config& config);
/// Reads every "config.<field>" entry back and validates the result; `where` (a file name)
/// prefixes errors naming a missing or malformed field.
Config config_from_metadata(const std::map<std::string, std::string>& metadata,
                            const std::string& where);

}  // namespace ddpm_policy
