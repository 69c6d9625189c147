// One episode of a run's policy, step by step: what `distill_pipeline trace` prints.
#include <nlohmann/json.hpp>

#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/stages.hpp"
#include "eval/episode_metrics.hpp"
#include "eval/sim_environment.hpp"

namespace distill_pipeline {

namespace {

nlohmann::json vector_json(const Eigen::VectorXd& values) {
  return std::vector<double>(values.data(), values.data() + values.size());
}

// Forwards to the simulation and prints each step as one JSON line.
class TracingEnvironment final : public eval::Environment {
 public:
  TracingEnvironment(eval::SimEnvironment& environment, std::ostream& out)
      : environment_(environment), out_(out) {}

  Eigen::VectorXd reset(std::uint64_t seed) override {
    Eigen::VectorXd observation = environment_.reset(seed);
    step_ = 0;
    out_ << nlohmann::json{{"step", 0}, {"observation", vector_json(observation)}}.dump() << "\n";
    return observation;
  }

  eval::StepOutcome step(const Eigen::VectorXd& action) override {
    eval::StepOutcome outcome = environment_.step(action);
    out_ << nlohmann::json{{"step", ++step_},
                           {"action", vector_json(action)},
                           {"reward", outcome.reward},
                           {"reward_terms", outcome.reward_terms},
                           {"counters", outcome.task_counters},
                           {"force_on_human", outcome.force_on_human},
                           {"success", outcome.success},
                           {"terminated", outcome.terminated},
                           {"truncated", outcome.truncated},
                           {"observation", vector_json(outcome.observation)}}
                .dump()
         << "\n";
    return outcome;
  }

 private:
  eval::SimEnvironment& environment_;
  std::ostream& out_;
  int step_ = 0;
};

}  // namespace

eval::EpisodeMetrics trace_episode(const std::filesystem::path& run_root,
                                   const std::string& policy_name, std::uint64_t seed,
                                   std::ostream& out) {
  const RunDirectory run = RunDirectory::open_existing(run_root);
  const PipelineConfig config = load_pipeline_config(run.path("config.yaml"));
  const std::vector<eval::NamedPolicy> policies = evaluation_policies(run, config);
  const auto named =
      std::find_if(policies.begin(), policies.end(),
                   [&](const eval::NamedPolicy& p) { return p.name == policy_name; });
  if (named == policies.end()) {
    std::string known;
    for (const eval::NamedPolicy& p : policies) known += (known.empty() ? "" : ", ") + p.name;
    throw std::invalid_argument(run_root.string() + ": no policy \"" + policy_name + "\" (it has " +
                                known + ")");
  }
  const std::string stage = stage_writing(policy_name);
  if (!run.finished(stage)) {
    throw std::invalid_argument(run_root.string() + ": the " + stage + " stage, which writes \"" +
                                policy_name + "\", has not finished");
  }
  const std::unique_ptr<eval::Policy> policy = named->make();
  eval::SimEnvironment environment(
      assistive_sim::Env(assistive_sim::task_factory(config.task)(), env_config(config)));
  TracingEnvironment tracing(environment, out);
  const eval::EpisodeMetrics metrics =
      eval::run_episode(tracing, *policy, seed, eval::EpisodeRequest{});
  out << nlohmann::json{{"summary",
                         {{"task", config.task},
                          {"policy", policy_name},
                          {"seed", seed},
                          {"success", metrics.success},
                          {"return", metrics.episode_return},
                          {"length", metrics.length},
                          {"steps_to_success", metrics.steps_to_success},
                          {"max_force_on_human", metrics.max_force_on_human},
                          {"mean_force_on_human", metrics.mean_force_on_human},
                          {"steps_force_above_limit", metrics.steps_force_above_limit},
                          {"counters", metrics.task_counters}}}}
             .dump()
      << "\n";
  return metrics;
}

}  // namespace distill_pipeline
