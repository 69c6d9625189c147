// assistive_sim_rollout: runs episodes of a task with a zero, random or scripted policy, with
// Gaussian noise on its actions if asked, and prints one JSON line per episode.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "assistive_sim/action_noise.hpp"
#include "assistive_sim/env.hpp"
#include "assistive_sim/scripted_controller.hpp"
#include "assistive_sim/task_registry.hpp"

namespace {

struct Options {
  std::string task = "feeding";
  std::string policy = "zero";
  int episodes = 1;
  std::uint64_t seed = 1001;
  bool terminate_on_success = true;
  double action_noise = 0.0;
  bool trace = false;
};

long parse_integer(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) {
    throw std::invalid_argument(flag + " must be an integer (got '" + text + "')");
  }
  return value;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help") {
      const auto joined = [](const std::vector<std::string>& names) {
        std::string text;
        for (const std::string& name : names) text += (text.empty() ? "" : "|") + name;
        return text;
      };
      std::cout
          << "usage: assistive_sim_rollout [--task " << Options().task
          << "] [--policy zero|random|scripted]\n"
             "       [--episodes N] [--seed S] [--no-terminate-on-success]\n"
             "       [--action-noise SIGMA]  (adds N(0, SIGMA^2) to each action component)\n"
             "       [--trace]  (also one JSON line per step: action, reward terms, counters,\n"
             "                   force on the person, observation)\n"
             "--task: "
          << joined(assistive_sim::registered_tasks())
          << "\n--policy scripted: " << joined(assistive_sim::scripted_tasks()) << "\n";
      std::exit(0);
    }
    if (flag == "--no-terminate-on-success") {
      o.terminate_on_success = false;
      continue;
    }
    if (flag == "--trace") {
      o.trace = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--task") {
      o.task = value;
    } else if (flag == "--policy") {
      if (value != "zero" && value != "random" && value != "scripted") {
        throw std::invalid_argument("--policy must be zero, random or scripted (got '" + value +
                                    "')");
      }
      o.policy = value;
    } else if (flag == "--episodes") {
      const long n = parse_integer(flag, value);
      if (n <= 0) throw std::invalid_argument("--episodes must be > 0 (got " + value + ")");
      o.episodes = static_cast<int>(n);
    } else if (flag == "--seed") {
      const long s = parse_integer(flag, value);
      if (s < 0) throw std::invalid_argument("--seed must be >= 0 (got " + value + ")");
      o.seed = static_cast<std::uint64_t>(s);
    } else if (flag == "--action-noise") {
      std::size_t used = 0;
      try {
        o.action_noise = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || !(o.action_noise >= 0.0) || !std::isfinite(o.action_noise)) {
        throw std::invalid_argument("--action-noise must be a finite number >= 0 (got '" + value +
                                    "')");
      }
    } else {
      throw std::invalid_argument("unknown flag '" + flag + "' (see --help)");
    }
  }
  return o;
}

// "[v0, v1, ...]"
std::string numbers_json(const Eigen::VectorXd& values) {
  std::string json = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    char number[32];
    std::snprintf(number, sizeof number, "%s%.9g", i > 0 ? ", " : "", values[i]);
    json += number;
  }
  return json + "]";
}

// "\"name\": value, " for each entry (the names are the tasks' identifiers).
template <class Named>
std::string named_values_json(const std::vector<Named>& entries) {
  std::string json;
  for (const Named& entry : entries) {
    char field[96];
    std::snprintf(field, sizeof field, "\"%s\": %.9g, ", entry.name, entry.value);
    json += field;
  }
  return json;
}

// {"name": value, ...} without the trailing ", "
template <class Named>
std::string named_values_object(const std::vector<Named>& entries) {
  std::string fields = named_values_json(entries);
  if (!fields.empty()) fields.resize(fields.size() - 2);
  return "{" + fields + "}";
}

// One step as distill_pipeline trace prints it, with the episode's index.
void print_step(int episode, int step, const Eigen::VectorXd& action,
                const assistive_sim::StepResult& result) {
  std::printf(
      "{\"episode\": %d, \"step\": %d, \"action\": %s, \"reward\": %.9g, \"reward_terms\": %s, "
      "\"counters\": %s, \"force_on_human\": %.9g, \"success\": %s, \"terminated\": %s, "
      "\"truncated\": %s, \"observation\": %s}\n",
      episode, step, numbers_json(action).c_str(), result.reward,
      named_values_object(result.info.reward_terms).c_str(),
      named_values_object(result.info.counters).c_str(), result.info.force_on_human,
      result.info.success ? "true" : "false", result.terminated ? "true" : "false",
      result.truncated ? "true" : "false", numbers_json(result.observation).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace assistive_sim;
  try {
    const Options o = parse(argc, argv);
    EnvConfig config;
    config.terminate_on_success = o.terminate_on_success;
    std::unique_ptr<Env> env;
    std::unique_ptr<ScriptedController> scripted;
    if (o.policy == "scripted") {
      ScriptedTask pair = make_scripted_task(o.task);
      env = std::make_unique<Env>(std::move(pair.task), config);
      scripted = std::move(pair.controller);
    } else {
      env = std::make_unique<Env>(task_factory(o.task)(), config);
    }
    StepResult result;
    for (int e = 0; e < o.episodes; ++e) {
      const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(e);
      std::mt19937_64 policy_rng(seed ^ 0x9e3779b97f4a7c15ULL);
      std::uniform_real_distribution<double> uniform(-1.0, 1.0);
      ActionNoise noise(o.action_noise, seed ^ 0x5851f42d4c957f2dULL);
      Eigen::VectorXd observation = env->reset(seed);
      if (scripted) scripted->reset();
      Eigen::VectorXd action = Eigen::VectorXd::Zero(env->action_size());
      double episode_return = 0.0, max_force = 0.0;
      int steps = 0;
      do {
        if (o.policy == "random") {
          for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = uniform(policy_rng);
        } else if (scripted) {
          action = scripted->act(observation);
        }
        Eigen::VectorXd applied = action;
        noise.perturb(applied);
        env->step(applied, result);
        observation = result.observation;
        episode_return += result.reward;
        max_force = std::max(max_force, result.info.force_on_human);
        ++steps;
        if (o.trace) print_step(e, steps, applied, result);
      } while (!result.terminated && !result.truncated);
      const std::string counters = named_values_json(result.info.counters);
      std::printf(
          "{\"task\": \"%s\", \"policy\": \"%s\", \"action_noise\": %g, \"episode\": %d, "
          "\"seed\": %llu, \"return\": %.6f, \"steps\": %d, \"success\": %s, "
          "%s\"max_force_on_human\": %.6f, \"terminated\": %s, \"truncated\": %s}\n",
          o.task.c_str(), o.policy.c_str(), o.action_noise, e,
          static_cast<unsigned long long>(seed), episode_return, steps,
          result.info.success ? "true" : "false", counters.c_str(), max_force,
          result.terminated ? "true" : "false", result.truncated ? "true" : "false");
      std::fflush(stdout);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}
