#pragma once
// Every PPO hyperparameter in one struct, with the source of each default, loadable from YAML.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ppo {

enum class Activation { kRelu, kTanh };

struct Config {
  // Run
  std::string env = "pendulum";            // bundled env the apps train on
  std::uint64_t seed = 1;                  // CleanRL default
  std::int64_t total_timesteps = 1000000;  // CleanRL default
  std::int64_t num_envs = 1;               // CleanRL default
  std::int64_t num_steps = 2048;           // CleanRL default (SB3 n_steps): rollout per env
  std::int64_t num_threads = 1;            // ours: threads stepping the envs
  // Optimisation
  double learning_rate = 3e-4;        // CleanRL and SB3 default
  bool anneal_lr = true;              // CleanRL default (SB3: constant)
  std::int64_t num_minibatches = 32;  // CleanRL default (minibatch 64 at 2048 x 1)
  std::int64_t update_epochs = 10;    // CleanRL default (SB3 n_epochs)
  double adam_epsilon = 1e-5;         // CleanRL and SB3 default
  double max_grad_norm = 0.5;         // CleanRL and SB3 default
  std::optional<double> target_kl;    // CleanRL and SB3 default None (no early stop)
  // Objective
  double gamma = 0.99;               // CleanRL and SB3 default
  double gae_lambda = 0.95;          // CleanRL and SB3 default
  double clip_coef = 0.2;            // CleanRL and SB3 default
  bool clip_vloss = true;            // CleanRL default (SB3: off)
  double ent_coef = 0.0;             // CleanRL and SB3 default
  double vf_coef = 0.5;              // CleanRL and SB3 default
  bool norm_adv = true;              // CleanRL and SB3 default, per minibatch
  bool bootstrap_truncation = true;  // SB3 >= 1.4 (CleanRL treats truncation as terminal)
  // Networks
  std::vector<std::int64_t> actor_hidden = {64, 64};   // CleanRL and SB3 default
  std::vector<std::int64_t> critic_hidden = {64, 64};  // CleanRL and SB3 default
  Activation activation = Activation::kRelu;           // the paper (CleanRL and SB3: tanh)
  double log_std_init = 0.0;                           // CleanRL and SB3 default
  // Normalisation
  bool normalize_observation = true;  // CleanRL default (SB3: VecNormalize opt-in)
  bool normalize_reward = true;       // CleanRL default (SB3: VecNormalize opt-in)
  double observation_clip = 10.0;     // CleanRL and SB3 VecNormalize default
  double reward_clip = 10.0;          // CleanRL and SB3 VecNormalize default

  std::int64_t batch_size() const { return num_envs * num_steps; }
  std::int64_t minibatch_size() const { return batch_size() / num_minibatches; }
  std::int64_t num_iterations() const { return total_timesteps / batch_size(); }

  /// Throws std::invalid_argument "<field> must be ... (got ...)" for the first bad field.
  void validate() const;
};

/// One line of help per field, in declaration order: {name, description}.
std::vector<std::pair<std::string, std::string>> config_field_help();

/// Reads a YAML map of Config fields (all optional; the rest keep their defaults). With a
/// non-empty `section`, reads the map under that top-level key instead. Unknown keys, wrong
/// types and invalid values throw std::invalid_argument "config <path>: <section.field> ...".
Config load_config(const std::string& path, const std::string& section = "");

/// As load_config, from YAML text; `source` stands for the file name in messages.
Config parse_config(const std::string& yaml_text, const std::string& source,
                    const std::string& section = "");

/// The config as a YAML map that load_config() reads back to an equal Config.
std::string to_yaml(const Config& config);

const char* activation_name(Activation activation);

}  // namespace ppo
