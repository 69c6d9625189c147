#include "distill_pipeline/pipeline_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <type_traits>

#include "ddpm_policy/config_fields.hpp"
#include "distill_pipeline/yaml_fields.hpp"

namespace distill_pipeline {

const std::vector<std::string>& known_tasks() {
  static const std::vector<std::string> tasks = {"feeding", "drinking", "bed_bathing",
                                                 "arm_manipulation"};
  return tasks;
}

const std::vector<std::string>& known_presets() {
  static const std::vector<std::string> presets = {"quick", "evening", "paper", "tiny"};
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

// Fields of the ddpm section: every ddpm_policy::Config field except the ones the pipeline sets.
bool in_ddpm_section(const std::string& name) {
  return name != "obs_dim" && name != "action_dim" && name != "seed";
}

constexpr long long kMaxThreads = 256;  // nn_core::set_num_threads's limit

// The optional `threads` field of the bc and ddpm sections: 1 when absent.
int training_threads(YamlFields& fields) {
  return fields.has("threads") ? static_cast<int>(fields.integer("threads", 1, kMaxThreads)) : 1;
}

// Writes `threads` unless it is 1, the value of configs made before the field existed.
void write_training_threads(YAML::Emitter& out, int threads) {
  if (threads != 1) out << YAML::Key << "threads" << YAML::Value << threads;
}

constexpr double kMaxNoiseScale = 100.0;

// The optional `noise_scale` field of the ddpm section: 1 when absent, and then not written.
float sampling_noise_scale(YamlFields& fields) {
  return fields.has("noise_scale")
             ? static_cast<float>(fields.number("noise_scale", 0.0, kMaxNoiseScale))
             : 1.0f;
}

void write_sampling_noise_scale(YAML::Emitter& out, float noise_scale) {
  if (noise_scale != 1.0f) {
    out << YAML::Key << "noise_scale" << YAML::Value << YAML::Precision(9) << noise_scale;
  }
}

const std::map<std::string, ppo::ActionMode>& action_mode_names() {
  static const std::map<std::string, ppo::ActionMode> names = {
      {"stochastic", ppo::ActionMode::kStochastic},
      {"deterministic", ppo::ActionMode::kDeterministic}};
  return names;
}

template <class Enum>
Enum enum_from(const std::map<std::string, Enum>& names, YamlFields& fields,
               const std::string& key) {
  const std::string text = fields.text(key);
  const auto found = names.find(text);
  if (found == names.end()) {
    std::string expected;
    for (const auto& [name, value] : names) expected += (expected.empty() ? "" : " or ") + name;
    throw std::invalid_argument(fields.where(key) + " must be " + expected + " (got '" + text +
                                "')");
  }
  return found->second;
}

template <class Enum>
std::string enum_name(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, candidate] : names) {
    if (candidate == value) return name;
  }
  throw std::logic_error("enum value without a name");
}

// Reads one field of the ddpm section; the ranges are ddpm_policy::Config::validate's.
struct DdpmFieldReader {
  YamlFields& fields;
  void operator()(const std::string& name, int& value, const char*) const {
    if (in_ddpm_section(name)) {
      value = static_cast<int>(fields.integer(name, std::numeric_limits<int>::min(), kMaxInt));
    }
  }
  void operator()(const std::string&, std::uint64_t&, const char*) const {}  // seed: set by us
  void operator()(const std::string& name, float& value, const char*) const {
    value = static_cast<float>(fields.number(name, -kHuge, kHuge));
  }
  void operator()(const std::string& name, double& value, const char*) const {
    value = fields.number(name, -kHuge, kHuge);
  }
  void operator()(const std::string& name, bool& value, const char*) const {
    value = fields.boolean(name);
  }
  void operator()(const std::string& name, ddpm_policy::BetaSchedule& value, const char*) const {
    value = enum_from(ddpm_policy::beta_schedule_names(), fields, name);
  }
  void operator()(const std::string& name, ddpm_policy::SamplerKind& value, const char*) const {
    value = enum_from(ddpm_policy::sampler_names(), fields, name);
  }
  static constexpr double kHuge = std::numeric_limits<double>::max();
};

// Emits one field of the ddpm section.
struct DdpmFieldWriter {
  YAML::Emitter& out;
  template <class T>
  void operator()(const std::string& name, const T& value, const char*) const {
    if (!in_ddpm_section(name)) return;
    out << YAML::Key << name << YAML::Value;
    if constexpr (std::is_same_v<T, ddpm_policy::BetaSchedule>) {
      out << enum_name(ddpm_policy::beta_schedule_names(), value);
    } else if constexpr (std::is_same_v<T, ddpm_policy::SamplerKind>) {
      out << enum_name(ddpm_policy::sampler_names(), value);
    } else if constexpr (std::is_floating_point_v<T>) {
      out << YAML::Precision(std::is_same_v<T, float> ? 9 : 17) << value;
    } else {
      out << value;
    }
  }
};

ddpm_policy::Config read_ddpm(YamlFields& fields, const std::string& file) {
  ddpm_policy::Config config;
  ddpm_policy::visit_config_fields(config, DdpmFieldReader{fields});
  fields.reject_unknown();
  // obs_dim and action_dim come from the dataset; validate the rest with placeholders.
  ddpm_policy::Config check = config;
  check.obs_dim = check.action_dim = 1;
  const std::string where = "config " + file;
  try {
    check.validate(where);
  } catch (const std::invalid_argument& e) {
    // "config FILE: field must be ..." -> "config FILE: ddpm.field must be ..."
    const std::string message = e.what();
    throw std::invalid_argument(where + ": ddpm." + message.substr(where.size() + 2));
  }
  return config;
}

ddpm_policy::MlpBcConfig read_bc(YamlFields& fields, const std::string& file) {
  ddpm_policy::MlpBcConfig config;
  const std::vector<long long> hidden = fields.integers("hidden", 1, 1 << 16);
  config.hidden.assign(hidden.begin(), hidden.end());
  config.learning_rate = static_cast<float>(fields.number("learning_rate", 1e-12, 1e3));
  config.weight_decay = static_cast<float>(fields.number("weight_decay", 0.0, 1e3));
  config.batch_size = static_cast<int>(fields.integer("batch_size", 1, kMaxInt));
  config.epochs = static_cast<int>(fields.integer("epochs", 1, kMaxInt));
  fields.reject_unknown();
  ddpm_policy::MlpBcConfig check = config;  // obs_dim and action_dim come from the dataset
  check.obs_dim = check.action_dim = 1;
  check.validate("config " + file + ": bc");
  return config;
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
  if (config.bc) config.bc->seed = seed + 2;
}

assistive_sim::EnvConfig env_config(const PipelineConfig& config) {
  assistive_sim::EnvConfig env;
  env.terminate_on_success = config.env.terminate_on_success;
  return env;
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
  config.collect.mode = enum_from(action_mode_names(), collect, "mode");
  config.collect.max_episodes = static_cast<int>(collect.integer("max_episodes", 1, kMaxInt));
  config.collect.keep_training_successes = collect.boolean("keep_training_successes");
  config.collect.first_seed = static_cast<std::uint64_t>(
      collect.integer("first_seed", 0, std::numeric_limits<long long>::max()));
  config.collect.threads = static_cast<int>(collect.integer("threads", 1, 256));
  collect.reject_unknown();

  YamlFields filter = top.section("filter");
  config.filter.max_trajectories = static_cast<int>(filter.integer("max_trajectories", 1, kMaxInt));
  config.filter.min_trajectories =
      static_cast<int>(filter.integer("min_trajectories", 1, config.filter.max_trajectories));
  config.filter.fill_with_best_returns = filter.boolean("fill_with_best_returns");
  filter.reject_unknown();

  if (top.has("bc")) {
    YamlFields bc = top.section("bc");
    config.bc_threads = training_threads(bc);
    config.bc = read_bc(bc, file);
  }
  YamlFields ddpm = top.section("ddpm");
  config.ddpm_threads = training_threads(ddpm);
  config.ddpm_noise_scale = sampling_noise_scale(ddpm);
  config.ddpm = read_ddpm(ddpm, file);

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
  out << YAML::Key << "mode" << YAML::Value << enum_name(action_mode_names(), config.collect.mode);
  out << YAML::Key << "max_episodes" << YAML::Value << config.collect.max_episodes;
  out << YAML::Key << "keep_training_successes" << YAML::Value
      << config.collect.keep_training_successes;
  out << YAML::Key << "first_seed" << YAML::Value << config.collect.first_seed;
  out << YAML::Key << "threads" << YAML::Value << config.collect.threads;
  out << YAML::EndMap;
  out << YAML::Key << "filter" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_trajectories" << YAML::Value << config.filter.max_trajectories;
  out << YAML::Key << "min_trajectories" << YAML::Value << config.filter.min_trajectories;
  out << YAML::Key << "fill_with_best_returns" << YAML::Value
      << config.filter.fill_with_best_returns;
  out << YAML::EndMap;
  if (config.bc) {  // absent from configs without the baseline, whose hashes stay as they were
    out << YAML::Key << "bc" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "hidden" << YAML::Value << YAML::Flow << config.bc->hidden;
    out << YAML::Key << "learning_rate" << YAML::Value << YAML::Precision(9)
        << config.bc->learning_rate;
    out << YAML::Key << "weight_decay" << YAML::Value << YAML::Precision(9)
        << config.bc->weight_decay;
    out << YAML::Key << "batch_size" << YAML::Value << config.bc->batch_size;
    out << YAML::Key << "epochs" << YAML::Value << config.bc->epochs;
    write_training_threads(out, config.bc_threads);
    out << YAML::EndMap;
  }
  out << YAML::Key << "ddpm" << YAML::Value << YAML::BeginMap;
  ddpm_policy::visit_config_fields(config.ddpm, DdpmFieldWriter{out});
  write_training_threads(out, config.ddpm_threads);
  write_sampling_noise_scale(out, config.ddpm_noise_scale);
  out << YAML::EndMap;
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
