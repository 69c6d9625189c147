#include "distill_pipeline/pipeline_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "distill_pipeline/yaml_fields.hpp"

namespace distill_pipeline {

const std::vector<std::string>& known_tasks() {
  static const std::vector<std::string> tasks = {"feeding", "drinking", "bed_bathing",
                                                 "arm_manipulation"};
  return tasks;
}

const std::vector<std::string>& known_presets() {
  static const std::vector<std::string> presets = {"quick", "paper", "tiny"};
  return presets;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

void require_known(const std::string& what, const std::string& name,
                   const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    throw std::invalid_argument("unknown " + what + " '" + name +
                                "' (expected one of: " + joined(known) + ")");
  }
}

constexpr long long kMaxInt = std::numeric_limits<int>::max();

ddpm_policy::BetaSchedule beta_schedule_from(const std::string& name, const std::string& where) {
  if (name == "squaredcos_cap_v2") return ddpm_policy::BetaSchedule::kSquaredCosCapV2;
  if (name == "linear") return ddpm_policy::BetaSchedule::kLinear;
  throw std::invalid_argument(where + " must be squaredcos_cap_v2 or linear (got '" + name + "')");
}

const char* beta_schedule_name(ddpm_policy::BetaSchedule schedule) {
  return schedule == ddpm_policy::BetaSchedule::kLinear ? "linear" : "squaredcos_cap_v2";
}

ddpm_policy::SamplerKind sampler_from(const std::string& name, const std::string& where) {
  if (name == "ddpm") return ddpm_policy::SamplerKind::kDdpm;
  if (name == "ddim") return ddpm_policy::SamplerKind::kDdim;
  throw std::invalid_argument(where + " must be ddpm or ddim (got '" + name + "')");
}

const char* sampler_name(ddpm_policy::SamplerKind sampler) {
  return sampler == ddpm_policy::SamplerKind::kDdim ? "ddim" : "ddpm";
}

ddpm_policy::Config read_ddpm(YamlFields fields) {
  ddpm_policy::Config c;
  c.obs_steps = static_cast<int>(fields.integer("obs_steps", 1, 64));
  c.horizon = static_cast<int>(fields.integer("horizon", 1, 256));
  c.action_steps = static_cast<int>(fields.integer("action_steps", 1, 256));
  c.n_layer = static_cast<int>(fields.integer("n_layer", 1, 64));
  c.n_head = static_cast<int>(fields.integer("n_head", 1, 64));
  c.n_emb = static_cast<int>(fields.integer("n_emb", 1, 4096));
  c.p_drop_emb = static_cast<float>(fields.number("p_drop_emb", 0.0, 1.0));
  c.p_drop_attn = static_cast<float>(fields.number("p_drop_attn", 0.0, 1.0));
  c.train_timesteps = static_cast<int>(fields.integer("train_timesteps", 1, 10000));
  c.beta_schedule = beta_schedule_from(fields.text("beta_schedule"), fields.where("beta_schedule"));
  c.beta_start = fields.number("beta_start", 0.0, 1.0);
  c.beta_end = fields.number("beta_end", 0.0, 1.0);
  c.clip_sample = fields.boolean("clip_sample");
  c.sampler = sampler_from(fields.text("sampler"), fields.where("sampler"));
  c.inference_steps = static_cast<int>(fields.integer("inference_steps", 1, 10000));
  c.learning_rate = static_cast<float>(fields.number("learning_rate", 0.0, 1.0));
  c.adam_beta1 = static_cast<float>(fields.number("adam_beta1", 0.0, 1.0));
  c.adam_beta2 = static_cast<float>(fields.number("adam_beta2", 0.0, 1.0));
  c.adam_eps = static_cast<float>(fields.number("adam_eps", 0.0, 1.0));
  c.weight_decay = static_cast<float>(fields.number("weight_decay", 0.0, 10.0));
  c.warmup_steps = static_cast<int>(fields.integer("warmup_steps", 0, kMaxInt));
  c.batch_size = static_cast<int>(fields.integer("batch_size", 1, 1 << 20));
  c.epochs = static_cast<int>(fields.integer("epochs", 1, kMaxInt));
  c.ema_power = static_cast<float>(fields.number("ema_power", 0.0, 10.0));
  c.ema_inv_gamma = static_cast<float>(fields.number("ema_inv_gamma", 0.0, 1e6));
  c.ema_min_decay = static_cast<float>(fields.number("ema_min_decay", 0.0, 1.0));
  c.ema_max_decay = static_cast<float>(fields.number("ema_max_decay", 0.0, 1.0));
  c.ema_update_after_step = static_cast<int>(fields.integer("ema_update_after_step", 0, kMaxInt));
  c.log_every_steps = static_cast<int>(fields.integer("log_every_steps", 1, kMaxInt));
  c.checkpoint_every_epochs =
      static_cast<int>(fields.integer("checkpoint_every_epochs", 1, kMaxInt));
  fields.reject_unknown();
  return c;
}

void emit_ddpm(YAML::Emitter& out, const ddpm_policy::Config& c) {
  out << YAML::BeginMap << YAML::Precision(9);
  out << YAML::Key << "obs_steps" << YAML::Value << c.obs_steps;
  out << YAML::Key << "horizon" << YAML::Value << c.horizon;
  out << YAML::Key << "action_steps" << YAML::Value << c.action_steps;
  out << YAML::Key << "n_layer" << YAML::Value << c.n_layer;
  out << YAML::Key << "n_head" << YAML::Value << c.n_head;
  out << YAML::Key << "n_emb" << YAML::Value << c.n_emb;
  out << YAML::Key << "p_drop_emb" << YAML::Value << c.p_drop_emb;
  out << YAML::Key << "p_drop_attn" << YAML::Value << c.p_drop_attn;
  out << YAML::Key << "train_timesteps" << YAML::Value << c.train_timesteps;
  out << YAML::Key << "beta_schedule" << YAML::Value << beta_schedule_name(c.beta_schedule);
  out << YAML::Key << "beta_start" << YAML::Value << YAML::Precision(17) << c.beta_start;
  out << YAML::Key << "beta_end" << YAML::Value << YAML::Precision(17) << c.beta_end;
  out << YAML::Key << "clip_sample" << YAML::Value << c.clip_sample;
  out << YAML::Key << "sampler" << YAML::Value << sampler_name(c.sampler);
  out << YAML::Key << "inference_steps" << YAML::Value << c.inference_steps;
  out << YAML::Key << "learning_rate" << YAML::Value << YAML::Precision(9) << c.learning_rate;
  out << YAML::Key << "adam_beta1" << YAML::Value << c.adam_beta1;
  out << YAML::Key << "adam_beta2" << YAML::Value << c.adam_beta2;
  out << YAML::Key << "adam_eps" << YAML::Value << c.adam_eps;
  out << YAML::Key << "weight_decay" << YAML::Value << c.weight_decay;
  out << YAML::Key << "warmup_steps" << YAML::Value << c.warmup_steps;
  out << YAML::Key << "batch_size" << YAML::Value << c.batch_size;
  out << YAML::Key << "epochs" << YAML::Value << c.epochs;
  out << YAML::Key << "ema_power" << YAML::Value << c.ema_power;
  out << YAML::Key << "ema_inv_gamma" << YAML::Value << c.ema_inv_gamma;
  out << YAML::Key << "ema_min_decay" << YAML::Value << c.ema_min_decay;
  out << YAML::Key << "ema_max_decay" << YAML::Value << c.ema_max_decay;
  out << YAML::Key << "ema_update_after_step" << YAML::Value << c.ema_update_after_step;
  out << YAML::Key << "log_every_steps" << YAML::Value << c.log_every_steps;
  out << YAML::Key << "checkpoint_every_epochs" << YAML::Value << c.checkpoint_every_epochs;
  out << YAML::EndMap;
}

}  // namespace

std::filesystem::path preset_path(const std::filesystem::path& config_dir, const std::string& task,
                                  const std::string& preset) {
  require_known("task", task, known_tasks());
  require_known("preset", preset, known_presets());
  return config_dir / task / (preset + ".yaml");
}

void set_seed(PipelineConfig& config, std::uint64_t seed) {
  config.seed = seed;
  config.ppo.seed = seed;
  config.ddpm.seed = seed + 1;
}

PipelineConfig load_pipeline_config(const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument("config " + file + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("config " + file + ": not valid YAML: " + e.what());
  }
  YamlFields top(root, file, "");
  PipelineConfig config;
  config.task = top.text("task");
  if (std::find(known_tasks().begin(), known_tasks().end(), config.task) == known_tasks().end()) {
    throw std::invalid_argument(top.where("task") + " must be one of " + joined(known_tasks()) +
                                " (got '" + config.task + "')");
  }
  config.preset = top.text("preset");
  const long long seed = top.integer("seed", 0, std::numeric_limits<long long>::max());

  YamlFields env = top.section("env");
  config.env.terminate_on_success = env.boolean("terminate_on_success");
  env.reject_unknown();

  top.section("ppo");  // read by ppo::load_config below
  const YAML::Node& const_root = root;
  for (const char* derived : {"seed", "env"}) {
    if (const_root["ppo"][derived]) {
      throw std::invalid_argument("config " + file + ": ppo." + derived +
                                  " must not be set (it derives from the top-level " +
                                  (std::string(derived) == "seed" ? "seed" : "task") + ")");
    }
  }
  config.ppo = ppo::load_config(file, "ppo");
  config.ppo.env = config.task;

  YamlFields collect = top.section("collect");
  config.collect.target_successes =
      static_cast<int>(collect.integer("target_successes", 1, kMaxInt));
  config.collect.max_episodes = static_cast<int>(collect.integer("max_episodes", 1, kMaxInt));
  config.collect.keep_training_successes = collect.boolean("keep_training_successes");
  config.collect.threads = static_cast<int>(collect.integer("threads", 1, 256));
  collect.reject_unknown();

  YamlFields filter = top.section("filter");
  config.filter.max_trajectories = static_cast<int>(filter.integer("max_trajectories", 1, kMaxInt));
  config.filter.min_trajectories =
      static_cast<int>(filter.integer("min_trajectories", 1, config.filter.max_trajectories));
  config.filter.fill_with_best_returns = filter.boolean("fill_with_best_returns");
  filter.reject_unknown();

  config.ddpm = read_ddpm(top.section("ddpm"));

  YamlFields eval = top.section("eval");
  config.eval.episodes = static_cast<int>(eval.integer("episodes", 1, kMaxInt));
  config.eval.first_seed = static_cast<std::uint64_t>(
      eval.integer("first_seed", 0, std::numeric_limits<long long>::max()));
  config.eval.threads = static_cast<int>(eval.integer("threads", 1, 256));
  config.eval.bootstrap_resamples =
      static_cast<int>(eval.integer("bootstrap_resamples", 1, 1000000));
  eval.reject_unknown();
  top.reject_unknown();

  set_seed(config, static_cast<std::uint64_t>(seed));  // ppo::load_config validated the rest
  // obs_dim and action_dim come from the dataset; validate the rest with placeholders.
  ddpm_policy::Config ddpm = config.ddpm;
  ddpm.obs_dim = ddpm.action_dim = 1;
  ddpm.validate("config " + file + ": ddpm");
  return config;
}

std::string to_yaml(const PipelineConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "task" << YAML::Value << config.task;
  out << YAML::Key << "preset" << YAML::Value << config.preset;
  out << YAML::Key << "seed" << YAML::Value << config.seed;
  out << YAML::Key << "env" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "terminate_on_success" << YAML::Value << config.env.terminate_on_success;
  out << YAML::EndMap;
  YAML::Node ppo = YAML::Load(ppo::to_yaml(config.ppo));
  ppo.remove("seed");
  ppo.remove("env");
  out << YAML::Key << "ppo" << YAML::Value << ppo;
  out << YAML::Key << "collect" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "target_successes" << YAML::Value << config.collect.target_successes;
  out << YAML::Key << "max_episodes" << YAML::Value << config.collect.max_episodes;
  out << YAML::Key << "keep_training_successes" << YAML::Value
      << config.collect.keep_training_successes;
  out << YAML::Key << "threads" << YAML::Value << config.collect.threads;
  out << YAML::EndMap;
  out << YAML::Key << "filter" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_trajectories" << YAML::Value << config.filter.max_trajectories;
  out << YAML::Key << "min_trajectories" << YAML::Value << config.filter.min_trajectories;
  out << YAML::Key << "fill_with_best_returns" << YAML::Value
      << config.filter.fill_with_best_returns;
  out << YAML::EndMap;
  out << YAML::Key << "ddpm" << YAML::Value;
  emit_ddpm(out, config.ddpm);
  out << YAML::Key << "eval" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "episodes" << YAML::Value << config.eval.episodes;
  out << YAML::Key << "first_seed" << YAML::Value << config.eval.first_seed;
  out << YAML::Key << "threads" << YAML::Value << config.eval.threads;
  out << YAML::Key << "bootstrap_resamples" << YAML::Value << config.eval.bootstrap_resamples;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace distill_pipeline
