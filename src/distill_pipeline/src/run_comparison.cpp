// Runs whose evaluation finished: opening one, and two side by side, paired on their shared
// seeds.
#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/run_directory.hpp"
#include "distill_pipeline/stages.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episodes_csv.hpp"

namespace distill_pipeline {

namespace {

eval::EvalReport finished_evaluation(const std::filesystem::path& run_root) {
  const RunDirectory run = open_evaluated_run(run_root);
  const std::filesystem::path episodes = run.path(run_files::kEpisodes);
  return eval::parse_episodes_csv(eval::read_whole_file(episodes), episodes.string());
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
  return eval::compare_evaluations(finished_evaluation(first_run), first_run.string(),
                                   finished_evaluation(second_run), second_run.string(), policies,
                                   eval::BootstrapRequest{});
}

}  // namespace distill_pipeline
