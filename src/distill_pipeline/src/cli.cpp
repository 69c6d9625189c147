#include "distill_pipeline/cli.hpp"

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>

#include "distill_pipeline/pipeline.hpp"

namespace distill_pipeline {

std::filesystem::path default_config_dir() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto beside =
        executable.parent_path().parent_path() / "share" / "distill_pipeline" / "config";
    if (std::filesystem::is_directory(beside)) return beside;
  }
  return DISTILL_PIPELINE_INSTALLED_CONFIG_DIR;
}

namespace {

struct RunOptions {
  std::string task = "feeding";
  std::string preset = "quick";
  std::string config_file;
  std::string out;
  std::optional<std::uint64_t> seed;
  bool overwrite = false;
  std::string stop_after;
  std::string config_dir;
  std::string reuse;
};

int run(const RunOptions& options, std::ostream& err) {
  const std::filesystem::path config_path =
      options.config_file.empty()
          ? preset_path(options.config_dir.empty() ? default_config_dir()
                                                   : std::filesystem::path(options.config_dir),
                        options.task, options.preset)
          : std::filesystem::path(options.config_file);
  RunRequest request;
  request.config = load_pipeline_config(config_path);
  if (options.seed) set_seed(request.config, *options.seed);
  request.out = options.out.empty() ? std::filesystem::path("runs") /
                                          (request.config.preset + "-" + request.config.task)
                                    : std::filesystem::path(options.out);
  request.overwrite = options.overwrite;
  request.stop_after_stage = options.stop_after;
  request.reuse_from = options.reuse;
  request.log = &err;
  err << "distill_pipeline: " << request.config.task << ", preset " << request.config.preset << " ("
      << config_path.string() << "), seed " << request.config.seed << ", run directory "
      << request.out.string() << std::endl;
  run_pipeline(request);
  if (request.stop_after_stage.empty()) {
    err << "distill_pipeline: report in " << (request.out / "eval" / "report.md").string()
        << std::endl;
  } else {
    err << "distill_pipeline: stopped after stage " << request.stop_after_stage << std::endl;
  }
  return 0;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "The paper's experiment in one command: train PPO briefly, keep its successful "
      "trajectories, fit a diffusion policy on them and compare both on the same seeds.\n"
      "Without a subcommand it runs the quick preset on Feeding into runs/quick-feeding.",
      "distill_pipeline"};
  app.require_subcommand(0, 1);
  RunOptions options;
  CLI::App* run_command = app.add_subcommand(
      "run",
      "Run every unfinished stage (ppo, collect, filter, bc, ddpm, eval, report); rerunning "
      "the same command resumes.");
  run_command
      ->add_option("--task", options.task, "feeding, drinking, bed_bathing or arm_manipulation")
      ->capture_default_str();
  run_command->add_option("--preset", options.preset, "quick, evening, paper or tiny")
      ->capture_default_str();
  run_command->add_option("--config", options.config_file,
                          "a YAML config of your own instead of --task/--preset");
  run_command->add_option("--out", options.out, "run directory (default: runs/PRESET-TASK)");
  run_command->add_option("--seed", options.seed, "master seed (replaces the preset's)");
  run_command->add_flag("--overwrite", options.overwrite,
                        "replace a run directory that holds a different config");
  run_command->add_option(
      "--stop-after", options.stop_after,
      "stop once this stage is finished (ppo, collect, filter, bc, ddpm, eval)");
  run_command
      ->add_option("--reuse", options.reuse,
                   "copy the finished stages of another run whose config agrees with this one "
                   "up to that stage (an ablation of ddpm or eval reuses PPO and the data)")
      ->check(CLI::ExistingDirectory);
  run_command->add_option("--config-dir", options.config_dir,
                          "directory of the shipped presets (default: the installed ones)");
  std::string report_dir;
  CLI::App* report_command =
      app.add_subcommand("report", "Rewrite and print the report of a finished run.");
  report_command->add_option("run_dir", report_dir, "the run directory, e.g. runs/quick-feeding")
      ->required();

  std::vector<std::string> compare_dirs;
  std::vector<std::string> compare_policies;
  bool compare_json = false;
  CLI::App* compare_command = app.add_subcommand(
      "compare",
      "Compare the same policies of two finished runs (a run and its ablation) on the "
      "evaluation seeds both ran: success with Wilson intervals, exact McNemar p, risk.");
  compare_command->add_option("run_dirs", compare_dirs, "the first and the second run directory")
      ->required()
      ->expected(2);
  compare_command->add_option("--policy", compare_policies,
                              "a policy to compare, e.g. Diffusion (repeatable; default: every "
                              "policy both runs evaluated)");
  compare_command->add_flag("--json", compare_json, "print JSON instead of Markdown");

  std::string trace_dir, trace_policy;
  std::uint64_t trace_seed = 0;
  CLI::App* trace_command = app.add_subcommand(
      "trace",
      "Play one episode of a run's policy from a seed, as the eval stage plays it, and print "
      "each step as a JSON line (action, reward terms, the task's counters, force on the "
      "person), then a summary line.");
  trace_command->add_option("run_dir", trace_dir, "the run directory")->required();
  trace_command
      ->add_option("--policy", trace_policy,
                   "PPO stochastic, PPO deterministic, Diffusion or MLP BC (its stage must have "
                   "finished)")
      ->required();
  trace_command->add_option("--seed", trace_seed, "the episode's reset seed")->required();

  std::vector<std::string> arguments;
  for (int i = argc - 1; i > 0; --i) arguments.emplace_back(argv[i]);  // CLI11 wants them reversed
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e, out, err);  // --help
    err << "error: " << e.what() << "\n(see distill_pipeline --help)" << std::endl;
    return 2;
  }
  try {
    if (report_command->parsed()) {
      write_report(report_dir, &out);
      return 0;
    }
    if (trace_command->parsed()) {
      trace_episode(trace_dir, trace_policy, trace_seed, out);
      return 0;
    }
    if (compare_command->parsed()) {
      const eval::EvaluationComparison comparison =
          compare_runs(compare_dirs[0], compare_dirs[1], compare_policies);
      out << (compare_json ? eval::comparison_json(comparison)
                           : eval::comparison_markdown(comparison));
      return 0;
    }
    return run(options, err);
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace distill_pipeline
