// ppo_train: trains PPO on a bundled env and writes a run directory:
//   config.yaml, log.csv, log.jsonl, checkpoint.safetensors (latest), policy.safetensors (final).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "ppo/bundled_envs.hpp"
#include "ppo/config.hpp"
#include "ppo/trainer.hpp"
#include "ppo/training_log.hpp"

namespace {

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out) throw std::invalid_argument("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Train PPO on a bundled env (pendulum, point_reach)."};
  std::string env, config_path, out_dir = "ppo_run", resume;
  std::optional<std::int64_t> steps;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> threads;
  std::int64_t checkpoint_every = 10;
  bool quiet = false;
  app.add_option("--env", env, "bundled env name (overrides the config)");
  app.add_option("--steps", steps, "total env steps (config total_timesteps)");
  app.add_option("--seed", seed, "run seed (config seed)");
  app.add_option("--config", config_path, "YAML config; fields: see --help-config");
  app.add_option("--threads", threads, "threads stepping the envs (config num_threads)");
  app.add_option("--out", out_dir, "run directory")->capture_default_str();
  app.add_option("--resume", resume, "continue from this checkpoint.safetensors (and its config)");
  app.add_option("--checkpoint-every", checkpoint_every, "updates between checkpoints")
      ->capture_default_str();
  app.add_flag("--quiet", quiet, "no progress lines");
  bool help_config = false;
  app.add_flag("--help-config", help_config, "list the config fields and exit");
  CLI11_PARSE(app, argc, argv);

  if (help_config) {
    for (const auto& [name, help] : ppo::config_field_help())
      std::printf("  %-22s %s\n", name.c_str(), help.c_str());
    return 0;
  }
  try {
    // A resumed run continues the checkpoint's config unless a file is given.
    ppo::Config config = !config_path.empty() ? ppo::load_config(config_path)
                         : !resume.empty()    ? ppo::Policy::load(resume).config()
                                              : ppo::Config{};
    if (!env.empty()) config.env = env;
    if (steps) config.total_timesteps = *steps;
    if (seed) config.seed = *seed;
    if (threads) config.num_threads = *threads;
    try {
      config.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("options: ") + e.what());
    }
    if (checkpoint_every <= 0)
      throw std::invalid_argument("--checkpoint-every must be > 0 (got " +
                                  std::to_string(checkpoint_every) + ")");

    const std::filesystem::path dir(out_dir);
    std::filesystem::create_directories(dir);
    ppo::Trainer trainer(config, ppo::bundled_env_factory(config.env));
    if (!resume.empty()) trainer.load_checkpoint(resume);
    write_text_atomically(dir / "config.yaml", ppo::to_yaml(config));
    const std::string csv = (dir / "log.csv").string(), jsonl = (dir / "log.jsonl").string();
    ppo::TrainingLog log =
        resume.empty() ? ppo::TrainingLog(csv, jsonl) : ppo::TrainingLog::append(csv, jsonl);
    const std::string checkpoint = (dir / "checkpoint.safetensors").string();
    trainer.set_update_callback([&](const ppo::UpdateStats& stats) {
      log.write(stats);
      if (!quiet) std::cout << ppo::progress_line(stats, config.num_iterations()) << std::endl;
      if (stats.iteration % checkpoint_every == 0 || stats.iteration == config.num_iterations())
        trainer.save_checkpoint(checkpoint);
    });
    trainer.train();
    trainer.policy().save((dir / "policy.safetensors").string());
    if (!quiet) std::cout << "wrote " << dir.string() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
}
