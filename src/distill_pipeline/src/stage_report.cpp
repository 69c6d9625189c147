// Stage report: Table 1 of this run (eval/report.md, report.json) and its plots.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "distill_pipeline/stages.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episode_recording.hpp"
#include "eval/episodes_csv.hpp"
#include "eval/recording_renderer.hpp"
#include "eval/report.hpp"
#include "eval/svg_plot.hpp"

namespace distill_pipeline {

namespace {

// Table 1 of the paper, for the reference column.
std::string paper_figures(const std::string& task) {
  static const std::map<std::string, std::string> figures = {
      {"feeding", "33 % -> 86 % (PPO 400k steps)"},
      {"drinking", "10 % -> 56 % (PPO 1M steps)"},
      {"bed_bathing", "2 % -> 12 % (PPO 2M steps)"},
      {"arm_manipulation", "19 % -> 71 % (PPO 1M steps)"}};
  const auto found = figures.find(task);
  return found == figures.end() ? "" : found->second;
}

std::string display_name(const std::string& task) {
  static const std::map<std::string, std::string> names = {
      {"feeding", "Feeding"},
      {"drinking", "Drinking"},
      {"bed_bathing", "Bed Bathing"},
      {"arm_manipulation", "Arm Manipulation"}};
  return names.at(task);
}

// The PPO learning curves from ppo/train_log.jsonl: x env steps; mean return and success rate.
struct LearningCurve {
  eval::Series mean_return{"mean return", {}, {}};
  eval::Series success_rate{"success rate", {}, {}};
};

LearningCurve learning_curve(const std::filesystem::path& path) {
  LearningCurve curve;
  std::istringstream lines(eval::read_whole_file(path));
  int line_number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_number;
    if (line.empty()) continue;
    try {
      const nlohmann::json row = nlohmann::json::parse(line);
      const double steps = row.at("env_steps").get<double>();
      // NaN is written as null: an update without finished episodes has no point.
      if (!row.at("mean_return").is_null()) {
        curve.mean_return.xs.push_back(steps);
        curve.mean_return.ys.push_back(row.at("mean_return").get<double>());
      }
      if (!row.at("success_rate").is_null()) {
        curve.success_rate.xs.push_back(steps);
        curve.success_rate.ys.push_back(row.at("success_rate").get<double>());
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("report: " + path.string() + ": line " +
                                  std::to_string(line_number) + ": " + e.what());
    }
  }
  return curve;
}

// A loss curve from a training log CSV with a header row (ddpm/loss.csv: epoch,step,loss,lr;
// bc/loss.csv: epoch,loss): columns `x` and `y` of every row. A resumed ddpm run appends the steps
// after its checkpoint again, so the last row of each x wins.
eval::Series loss_series(const std::filesystem::path& path, std::size_t x, std::size_t y) {
  std::istringstream lines(eval::read_whole_file(path));
  std::map<double, double> y_by_x;
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::vector<double> values;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      values.push_back(std::atof(field.c_str()));
    }
    if (values.size() > std::max(x, y)) y_by_x[values[x]] = values[y];
  }
  eval::Series series{"loss", {}, {}};
  for (const auto& [x_value, y_value] : y_by_x) {
    series.xs.push_back(x_value);
    series.ys.push_back(y_value);
  }
  return series;
}

void write_plot_if_points(const std::filesystem::path& path, const eval::LinePlot& plot) {
  for (const eval::Series& series : plot.series) {
    if (!series.xs.empty()) {
      eval::write_file_atomically(path, eval::line_plot_svg(plot));
      return;
    }
  }
}

// Contact sheets of the episodes the eval stage recorded (eval/recordings/<slug>_episode_K.json):
// six keyframes side by side per episode, in eval/sheets/. Appends figures and the outputs.
void write_contact_sheets(const RunDirectory& run, eval::Report& report,
                          std::vector<std::string>& outputs) {
  const std::filesystem::path directory = run.path("eval/recordings");
  if (!std::filesystem::is_directory(directory)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  constexpr int kKeyframes = 6;
  try {
    for (const std::filesystem::path& file : files) {
      const eval::EpisodeRecording recording = eval::read_recording(file);
      eval::RenderOptions options;
      options.width = 320;
      options.height = 240;
      eval::RecordingRenderer renderer(recording, options);
      const std::string stem = file.stem().string();
      const std::string relative = "eval/sheets/" + stem + ".png";
      eval::write_png(run.path(relative), renderer.contact_sheet(kKeyframes));
      outputs.push_back(relative);
      const std::string episode = stem.substr(stem.rfind('_') + 1);
      report.figures.push_back({recording.policy + ", episode " + episode + " (seed " +
                                    std::to_string(recording.seed) +
                                    "): " + (recording.success ? "success" : "failure") + ", " +
                                    std::to_string(kKeyframes) + " keyframes of " +
                                    std::to_string(renderer.frame_count() - 1) + " steps",
                                "sheets/" + stem + ".png"});
    }
  } catch (const std::runtime_error& e) {  // no OSMesa context: the tables still matter
    report.notes.push_back(std::string("Contact sheets not rendered: ") + e.what() + ".");
  }
}

std::vector<std::string> write_report_files(const RunDirectory& run, const PipelineConfig& config,
                                            std::ostream* log) {
  using namespace run_files;
  const eval::EvalReport evaluation = eval::parse_episodes_csv(
      eval::read_whole_file(run.path(kEpisodes)), run.path(kEpisodes).string());
  eval::BootstrapRequest bootstrap;
  bootstrap.resamples = config.eval.bootstrap_resamples;
  bootstrap.seed = config.seed;
  std::vector<std::pair<std::string, std::string>> pairs = {
      {policy_names::kPpoStochastic, policy_names::kDiffusion},
      {policy_names::kPpoDeterministic, policy_names::kDiffusion}};
  const bool has_bc = config.bc.has_value();  // then the eval stage ran MLP BC
  if (has_bc) {
    // Diffusion against the baseline, and the baseline against PPO: is distilling the successes
    // with a plain regression already enough to beat the policy they came from?
    pairs.push_back({policy_names::kMlpBc, policy_names::kDiffusion});
    pairs.push_back({policy_names::kPpoStochastic, policy_names::kMlpBc});
    pairs.push_back({policy_names::kPpoDeterministic, policy_names::kMlpBc});
  }
  eval::TaskResult task =
      eval::task_result(display_name(config.task), evaluation, pairs, bootstrap);
  task.reference = paper_figures(config.task);

  nlohmann::json filter;
  try {
    filter = nlohmann::json::parse(eval::read_whole_file(run.path(kFilterSummary)));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("report: " + run.path(kFilterSummary).string() + ": " + e.what());
  }
  eval::Report report;
  report.title = "Distilling PPO into a diffusion policy: " + display_name(config.task) + " (" +
                 config.preset + " preset)";
  report.tasks.push_back(task);
  report.notes = {
      "PPO: " + std::to_string(config.ppo.num_iterations() * config.ppo.batch_size()) +
          " environment steps (ppo.total_timesteps " + std::to_string(config.ppo.total_timesteps) +
          "), seed " + std::to_string(config.seed) + ".",
      "Data: " + filter.at("rollouts").dump() +
          (config.collect.mode == ppo::ActionMode::kStochastic ? " stochastic" : " deterministic") +
          " PPO roll-outs; the diffusion policy learned from " + filter.at("trajectories").dump() +
          " trajectories (" + filter.at("collected_successes").dump() + " collected successes, " +
          filter.at("training_successes").dump() + " kept from training" +
          (filter.at("filled_with_best_failures").get<int>() > 0
               ? ", " + filter.at("filled_with_best_failures").dump() +
                     " best-return failures filled in: smoke-test preset, not the method"
               : std::string()) +
          ").",
      "Evaluation: every policy on the same " + std::to_string(config.eval.episodes) +
          " episode seeds " + std::to_string(config.eval.first_seed) + " .. " +
          std::to_string(config.eval.first_seed + config.eval.episodes - 1) + "; episodes " +
          (config.env.terminate_on_success ? "end on success (the paper's setting)"
                                           : "end only at the time limit") +
          ".",
      "Success intervals: Wilson 95 %. p: exact two-sided McNemar test on the paired outcomes. "
      "Return intervals: percentile bootstrap (" +
          std::to_string(config.eval.bootstrap_resamples) + " resamples, seed " +
          std::to_string(config.seed) + ").",
      "Config hash (SHA-256 of config.yaml): " + run.config_hash() + "."};
  if (has_bc) {
    std::ostringstream note;
    note << "MLP BC: the baseline without diffusion (robomimic's BC): the current observation "
            "through a ReLU MLP [";
    for (std::size_t i = 0; i < config.bc->hidden.size(); ++i) {
      note << (i ? ", " : "") << config.bc->hidden[i];
    }
    note << "] and a tanh to the action, MSE, Adam lr " << config.bc->learning_rate << ", batch "
         << config.bc->batch_size << ", " << config.bc->epochs
         << " epochs, on the same trajectories as the diffusion policy.";
    report.notes.insert(report.notes.end() - 2, note.str());
  }
  std::vector<std::string> outputs = {kReportMarkdown, kReportJson};
  write_contact_sheets(run, report, outputs);
  eval::write_file_atomically(run.path(kReportMarkdown), eval::report_markdown(report));
  eval::write_file_atomically(run.path(kReportJson), eval::report_json(report));

  const LearningCurve curve = learning_curve(run.path(kPpoLog));
  write_plot_if_points(run.path("eval/ppo_return.svg"),
                       {"PPO learning curve: " + display_name(config.task),
                        "environment steps",
                        "mean episode return",
                        {curve.mean_return}});
  write_plot_if_points(run.path("eval/ppo_success.svg"),
                       {"PPO training success rate: " + display_name(config.task),
                        "environment steps",
                        "success rate",
                        {curve.success_rate}});
  write_plot_if_points(run.path("eval/ddpm_loss.svg"), {"Diffusion training loss",
                                                        "optimiser steps",
                                                        "epsilon MSE",
                                                        {loss_series(run.path(kDdpmLoss), 1, 2)}});
  if (has_bc) {
    write_plot_if_points(run.path("eval/bc_loss.svg"), {"MLP BC training loss",
                                                        "epoch",
                                                        "action MSE (normalised)",
                                                        {loss_series(run.path(kBcLoss), 0, 1)}});
  }
  eval::BarPlot bars;
  bars.title = "Success rate, " + display_name(config.task) + " (Wilson 95 %)";
  bars.y_label = "success rate";
  for (const eval::PolicySummary& policy : task.policies) {
    bars.bars.push_back({policy.name, policy.success_rate, policy.success_interval});
  }
  eval::write_file_atomically(run.path("eval/success_rates.svg"), eval::bar_plot_svg(bars));
  if (log != nullptr) *log << eval::report_markdown(report);
  return outputs;
}

}  // namespace

std::vector<std::string> run_report_stage(const StageContext& context) {
  return write_report_files(context.run, context.config, &context.log);
}

void write_report(const std::filesystem::path& run_root, std::ostream* log) {
  const RunDirectory run = open_evaluated_run(run_root);
  write_report_files(run, load_pipeline_config(run.path("config.yaml")), log);
}

}  // namespace distill_pipeline
