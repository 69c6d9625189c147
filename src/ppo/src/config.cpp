#include "ppo/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace ppo {
namespace {

std::string format_double(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] void fail(const std::string& field, const std::string& rule, const std::string& got) {
  throw std::invalid_argument(field + " must be " + rule + " (got " + got + ")");
}

void require_positive(const std::string& field, std::int64_t value) {
  if (value <= 0) fail(field, "> 0", std::to_string(value));
}

void require_positive(const std::string& field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(field, "> 0", format_double(value));
}

void require_unit_interval(const std::string& field, double value) {
  if (!(value >= 0.0 && value <= 1.0)) fail(field, "in [0, 1]", format_double(value));
}

void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(field, ">= 0", format_double(value));
}

void require_hidden(const std::string& field, const std::vector<std::int64_t>& sizes) {
  if (sizes.empty()) fail(field, "a non-empty list of layer sizes", "[]");
  for (std::int64_t size : sizes)
    if (size <= 0) fail(field, "a list of sizes > 0", std::to_string(size));
}

// Reading, writing and describing one field of Config, so that loading, saving and --help share
// one list of names.
struct Field {
  const char* name;
  const char* help;
  std::function<void(Config&, const YAML::Node&)> read;
  std::function<void(const Config&, YAML::Emitter&)> write;
};

template <typename T>
Field scalar(const char* name, const char* help, T Config::*member) {
  return Field{name, help, [member](Config& c, const YAML::Node& n) { c.*member = n.as<T>(); },
               [member](const Config& c, YAML::Emitter& out) { out << c.*member; }};
}

Field real(const char* name, const char* help, double Config::*member) {
  return Field{
      name, help, [member](Config& c, const YAML::Node& n) { c.*member = n.as<double>(); },
      [member](const Config& c, YAML::Emitter& out) { out << YAML::Precision(17) << c.*member; }};
}

Field layers(const char* name, const char* help, std::vector<std::int64_t> Config::*member) {
  return Field{
      name, help,
      [member](Config& c, const YAML::Node& n) { c.*member = n.as<std::vector<std::int64_t>>(); },
      [member](const Config& c, YAML::Emitter& out) { out << YAML::Flow << c.*member; }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      scalar("env", "bundled env the apps train on (pendulum, point_reach)", &Config::env),
      scalar("seed", "seed of the whole run (envs, init, sampling, shuffling)", &Config::seed),
      scalar("total_timesteps", "env steps to train for", &Config::total_timesteps),
      scalar("num_envs", "parallel sub-envs", &Config::num_envs),
      scalar("num_steps", "rollout length per sub-env per update", &Config::num_steps),
      scalar("num_threads", "threads that step the sub-envs", &Config::num_threads),
      real("learning_rate", "Adam learning rate", &Config::learning_rate),
      scalar("anneal_lr", "decay the learning rate linearly to 0", &Config::anneal_lr),
      scalar("num_minibatches", "minibatches per epoch", &Config::num_minibatches),
      scalar("update_epochs", "passes over each rollout", &Config::update_epochs),
      real("adam_epsilon", "Adam epsilon", &Config::adam_epsilon),
      real("max_grad_norm", "global gradient-norm clip", &Config::max_grad_norm),
      Field{"target_kl", "stop the epochs when approx KL exceeds this (null: never)",
            [](Config& c, const YAML::Node& n) {
              if (n.IsNull())
                c.target_kl.reset();
              else
                c.target_kl = n.as<double>();
            },
            [](const Config& c, YAML::Emitter& out) {
              if (c.target_kl)
                out << YAML::Precision(17) << *c.target_kl;
              else
                out << YAML::Null;
            }},
      real("gamma", "discount factor", &Config::gamma),
      real("gae_lambda", "GAE lambda", &Config::gae_lambda),
      real("clip_coef", "surrogate clipping coefficient", &Config::clip_coef),
      scalar("clip_vloss", "clip the value loss around the old values", &Config::clip_vloss),
      real("ent_coef", "entropy bonus coefficient", &Config::ent_coef),
      real("vf_coef", "value loss coefficient", &Config::vf_coef),
      scalar("norm_adv", "normalise advantages per minibatch", &Config::norm_adv),
      scalar("bootstrap_truncation", "bootstrap with V(s') when a time limit cuts an episode",
             &Config::bootstrap_truncation),
      layers("actor_hidden", "hidden layer sizes of the actor", &Config::actor_hidden),
      layers("critic_hidden", "hidden layer sizes of the critic", &Config::critic_hidden),
      Field{"activation", "hidden activation: relu or tanh",
            [](Config& c, const YAML::Node& n) {
              const std::string name = n.as<std::string>();
              if (name == "relu")
                c.activation = Activation::kRelu;
              else if (name == "tanh")
                c.activation = Activation::kTanh;
              else
                fail("activation", "relu or tanh", "'" + name + "'");
            },
            [](const Config& c, YAML::Emitter& out) { out << activation_name(c.activation); }},
      real("log_std_init", "initial log standard deviation of the policy", &Config::log_std_init),
      scalar("normalize_observation", "running observation normalisation",
             &Config::normalize_observation),
      scalar("normalize_reward", "scale rewards by the running return std",
             &Config::normalize_reward),
      real("observation_clip", "clip of normalised observations", &Config::observation_clip),
      real("reward_clip", "clip of scaled rewards", &Config::reward_clip),
  };
  return table;
}

}  // namespace

const char* activation_name(Activation activation) {
  return activation == Activation::kRelu ? "relu" : "tanh";
}

void Config::validate() const {
  if (env.empty()) fail("env", "a non-empty env name", "''");
  require_positive("total_timesteps", total_timesteps);
  require_positive("num_envs", num_envs);
  require_positive("num_steps", num_steps);
  require_positive("num_threads", num_threads);
  require_positive("learning_rate", learning_rate);
  require_positive("num_minibatches", num_minibatches);
  require_positive("update_epochs", update_epochs);
  require_positive("adam_epsilon", adam_epsilon);
  require_positive("max_grad_norm", max_grad_norm);
  if (target_kl) require_positive("target_kl", *target_kl);
  require_unit_interval("gamma", gamma);
  require_unit_interval("gae_lambda", gae_lambda);
  require_positive("clip_coef", clip_coef);
  require_non_negative("ent_coef", ent_coef);
  require_non_negative("vf_coef", vf_coef);
  require_hidden("actor_hidden", actor_hidden);
  require_hidden("critic_hidden", critic_hidden);
  if (!std::isfinite(log_std_init)) fail("log_std_init", "finite", format_double(log_std_init));
  require_positive("observation_clip", observation_clip);
  require_positive("reward_clip", reward_clip);
  if (batch_size() % num_minibatches != 0)
    fail("num_minibatches", "a divisor of num_envs * num_steps = " + std::to_string(batch_size()),
         std::to_string(num_minibatches));
  if (minibatch_size() < 2)
    fail("num_minibatches", "at most batch_size / 2 = " + std::to_string(batch_size() / 2),
         std::to_string(num_minibatches));
  if (total_timesteps < batch_size())
    fail("total_timesteps", ">= num_envs * num_steps = " + std::to_string(batch_size()),
         std::to_string(total_timesteps));
}

std::vector<std::pair<std::string, std::string>> config_field_help() {
  std::vector<std::pair<std::string, std::string>> help;
  for (const auto& field : fields()) help.emplace_back(field.name, field.help);
  return help;
}

namespace {

Config config_from_node(const YAML::Node& root, const std::string& where,
                        const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  YAML::Node map = root;
  if (!section.empty()) {
    if (!root.IsMap() || !root[section])
      throw std::invalid_argument(where + "missing top-level section '" + section + "'");
    map = root[section];
  }
  Config config;
  if (map.IsNull()) return config;
  if (!map.IsMap())
    throw std::invalid_argument(where + (section.empty() ? "the document" : section) +
                                " must be a map of field: value");
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    const Field* field = nullptr;
    for (const auto& f : fields())
      if (key == f.name) field = &f;
    if (field == nullptr) throw std::invalid_argument(where + "unknown field " + prefix + key);
    try {
      field->read(config, entry.second);
    } catch (const YAML::Exception&) {
      std::ostringstream got;
      got << entry.second;
      throw std::invalid_argument(where + prefix + key + " has the wrong type (got '" + got.str() +
                                  "'; see the default in ppo/config.hpp)");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + prefix + e.what());
    }
  }
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + prefix + e.what());
  }
  return config;
}

}  // namespace

Config load_config(const std::string& path, const std::string& section) {
  const std::string where = "config " + path + ": ";
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(where + "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + "not valid YAML: " + e.what());
  }
  return config_from_node(root, where, section);
}

Config parse_config(const std::string& yaml_text, const std::string& source,
                    const std::string& section) {
  const std::string where = "config " + source + ": ";
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + "not valid YAML: " + e.what());
  }
  return config_from_node(root, where, section);
}

std::string to_yaml(const Config& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& field : fields()) {
    out << YAML::Key << field.name << YAML::Value;
    field.write(config, out);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace ppo
