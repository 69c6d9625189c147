// Stage eval: PPO (stochastic and deterministic), the diffusion policy and, when the config has
// one, the MLP BC baseline on the same eval.episodes seeds, in parallel; one row per (policy,
// episode) in eval/episodes.csv. The first success and the first failure of each policy are
// replayed from their seeds with a scene recorder (eval/recordings/), for the report's contact
// sheets and `eval_render`.
#include <algorithm>

#include "ddpm_policy/checkpoint.hpp"
#include "distill_pipeline/diffusion_eval_policy.hpp"
#include "distill_pipeline/mlp_bc_eval_policy.hpp"
#include "distill_pipeline/ppo_eval_policy.hpp"
#include "distill_pipeline/progress.hpp"
#include "distill_pipeline/stages.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episode_recording.hpp"
#include "eval/episodes_csv.hpp"
#include "eval/evaluation.hpp"
#include "eval/sim_environment.hpp"

namespace distill_pipeline {

namespace {

// Replays the first success and the first failure of every policy with a recorder. Episodes are
// reproduced by their seed (fresh env and policy, Policy::reset(seed)); a replay that ends
// differently from its evaluation is reported in the log, and its recording keeps its own
// outcome. A task whose scene does not render gets no recordings.
std::vector<std::string> record_chosen_episodes(const StageContext& context,
                                                const std::vector<eval::NamedPolicy>& policies,
                                                const eval::EvalReport& report,
                                                const eval::EpisodeRequest& episode_request) {
  const PipelineConfig& config = context.config;
  const assistive_sim::TaskFactory make_task = assistive_sim::task_factory(config.task);
  std::vector<std::string> outputs;
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const std::vector<eval::EpisodeMetrics>& episodes = report.episodes[p];
    for (const bool success : {true, false}) {
      const auto chosen =
          std::find_if(episodes.begin(), episodes.end(),
                       [&](const eval::EpisodeMetrics& e) { return e.success == success; });
      if (chosen == episodes.end()) continue;
      eval::SimEnvironment environment(assistive_sim::Env(make_task(), env_config(config)));
      environment.reset(chosen->seed);
      if (environment.scene_view().world == nullptr) {
        context.log << "eval: task " << config.task << " does not render; no episode recordings"
                    << std::endl;
        return outputs;
      }
      const std::unique_ptr<eval::Policy> policy = policies[p].make();
      eval::EpisodeRecording recording;
      const eval::EpisodeMetrics replay =
          eval::record_episode(environment, *policy, chosen->seed, episode_request, config.task,
                               policies[p].name, recording);
      if (replay.success != chosen->success || replay.length != chosen->length) {
        context.log << "eval: warning: the replay of " << policies[p].name << " seed "
                    << chosen->seed << " ended differently from its evaluation (success "
                    << replay.success << " vs " << chosen->success << ", length " << replay.length
                    << " vs " << chosen->length << ")" << std::endl;
      }
      const std::string relative = eval::recording_path("", eval::policy_slug(policies[p].name),
                                                        static_cast<int>(chosen - episodes.begin()))
                                       .string();
      eval::write_recording(context.run.path(relative), recording);
      outputs.push_back(relative);
    }
  }
  return outputs;
}

}  // namespace

std::string stage_writing(const std::string& policy) {
  if (policy == policy_names::kDiffusion) return "ddpm";
  if (policy == policy_names::kMlpBc) return "bc";
  return "ppo";
}

std::vector<eval::NamedPolicy> evaluation_policies(const RunDirectory& run,
                                                   const PipelineConfig& config) {
  const std::string ppo_path = run.path(run_files::kPpoPolicy).string();
  const std::string ddpm_path = run.path(run_files::kDdpmCheckpoint).string();
  const auto ppo_policy = [ppo_path](ppo::ActionMode mode) {
    return [ppo_path, mode]() -> std::unique_ptr<eval::Policy> {
      return std::make_unique<PpoEvalPolicy>(ppo::Policy::load(ppo_path), mode);
    };
  };
  // The config's sampler, which a run reusing another run's ddpm stage may change.
  const ddpm_policy::SamplerSettings sampler{config.ddpm.sampler, config.ddpm.inference_steps,
                                             config.ddpm_noise_scale};
  std::vector<eval::NamedPolicy> policies = {
      {policy_names::kPpoStochastic, ppo_policy(ppo::ActionMode::kStochastic)},
      {policy_names::kPpoDeterministic, ppo_policy(ppo::ActionMode::kDeterministic)},
      {policy_names::kDiffusion, [ddpm_path, sampler]() -> std::unique_ptr<eval::Policy> {
         return std::make_unique<DiffusionEvalPolicy>(ddpm_policy::load_policy(ddpm_path, sampler));
       }}};
  if (config.bc) {
    const std::string bc_path = run.path(run_files::kBcPolicy).string();
    policies.push_back({policy_names::kMlpBc, [bc_path]() -> std::unique_ptr<eval::Policy> {
                          return std::make_unique<MlpBcEvalPolicy>(
                              ddpm_policy::MlpBcPolicy::load(bc_path));
                        }});
  }
  return policies;
}

std::vector<std::string> run_eval_stage(const StageContext& context) {
  const PipelineConfig& config = context.config;
  const std::vector<eval::NamedPolicy> policies = evaluation_policies(context.run, config);

  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(config.eval.first_seed, config.eval.episodes);
  request.num_threads = config.eval.threads;
  const std::int64_t total = static_cast<std::int64_t>(policies.size()) * config.eval.episodes;
  Progress progress(context.log, "eval", "episodes", total);
  std::int64_t finished_before = 0;  // episodes of the policies already done
  request.on_episode_done = [&](const std::string& name, std::size_t done, std::size_t count) {
    if (done == count) finished_before += static_cast<std::int64_t>(count);
    progress.update(finished_before + (done == count ? 0 : static_cast<std::int64_t>(done)), name);
  };
  const assistive_sim::TaskFactory make_task = assistive_sim::task_factory(config.task);
  const eval::EvalReport report = eval::evaluate(
      [&make_task, env = env_config(config)] {
        return std::make_unique<eval::SimEnvironment>(assistive_sim::Env(make_task(), env));
      },
      policies, request);
  eval::write_file_atomically(context.run.path(run_files::kEpisodes), eval::episodes_csv(report));
  std::vector<std::string> outputs = {run_files::kEpisodes};
  const auto outputs_recorded = record_chosen_episodes(context, policies, report, request.episode);
  outputs.insert(outputs.end(), outputs_recorded.begin(), outputs_recorded.end());
  return outputs;
}

}  // namespace distill_pipeline
