// Runs whose evaluation finished: opening one, and two side by side, paired on their shared
// seeds.
#include <yaml-cpp/yaml.h>

#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/run_directory.hpp"
#include "distill_pipeline/stages.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episodes_csv.hpp"

namespace distill_pipeline {

namespace {

struct FinishedEvaluation {
  std::string task;
  eval::EvalReport evaluation;
};

FinishedEvaluation finished_evaluation(const std::filesystem::path& run_root) {
  const RunDirectory run = open_evaluated_run(run_root);
  const std::filesystem::path config = run.path("config.yaml");
  std::string task;
  try {
    task = YAML::LoadFile(config.string())["task"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(config.string() + ": task: " + e.what());
  }
  const std::filesystem::path episodes = run.path(run_files::kEpisodes);
  return {task, eval::parse_episodes_csv(eval::read_whole_file(episodes), episodes.string())};
}

}  // namespace

RunDirectory open_evaluated_run(const std::filesystem::path& root) {
  RunDirectory run = RunDirectory::open_existing(root);
  if (!run.finished("eval")) {
    throw std::invalid_argument("run directory " + root.string() +
                                " has no finished eval stage; run the pipeline first");
  }
  return run;
}

eval::EvaluationComparison compare_runs(const std::filesystem::path& first_run,
                                        const std::filesystem::path& second_run,
                                        const std::vector<std::string>& policies) {
  const FinishedEvaluation first = finished_evaluation(first_run);
  const FinishedEvaluation second = finished_evaluation(second_run);
  if (first.task != second.task) {
    throw std::invalid_argument(first_run.string() + " is a " + first.task + " run and " +
                                second_run.string() + " a " + second.task +
                                " run: only runs of one task can be paired");
  }
  return eval::compare_evaluations(first.evaluation, first_run.string(), second.evaluation,
                                   second_run.string(), policies, eval::BootstrapRequest{});
}

}  // namespace distill_pipeline
