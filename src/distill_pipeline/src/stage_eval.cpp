// Stage eval: PPO (stochastic and deterministic) and the diffusion policy on the same
// eval.episodes seeds, in parallel; one row per (policy, episode) in eval/episodes.csv.
#include "ddpm_policy/checkpoint.hpp"
#include "distill_pipeline/diffusion_eval_policy.hpp"
#include "distill_pipeline/ppo_eval_policy.hpp"
#include "distill_pipeline/progress.hpp"
#include "distill_pipeline/stages.hpp"
#include "eval/atomic_file.hpp"
#include "eval/episodes_csv.hpp"
#include "eval/evaluation.hpp"
#include "eval/sim_environment.hpp"

namespace distill_pipeline {

std::vector<std::string> run_eval_stage(const StageContext& context) {
  const PipelineConfig& config = context.config;
  const std::string ppo_path = context.run.path(run_files::kPpoPolicy).string();
  const std::string ddpm_path = context.run.path(run_files::kDdpmCheckpoint).string();
  const auto ppo_policy = [ppo_path](ppo::ActionMode mode) {
    return [ppo_path, mode]() -> std::unique_ptr<eval::Policy> {
      return std::make_unique<PpoEvalPolicy>(ppo::Policy::load(ppo_path), mode);
    };
  };
  const std::vector<eval::NamedPolicy> policies = {
      {policy_names::kPpoStochastic, ppo_policy(ppo::ActionMode::kStochastic)},
      {policy_names::kPpoDeterministic, ppo_policy(ppo::ActionMode::kDeterministic)},
      {policy_names::kDiffusion, [ddpm_path]() -> std::unique_ptr<eval::Policy> {
         return std::make_unique<DiffusionEvalPolicy>(ddpm_policy::load_policy(ddpm_path));
       }}};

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
  return {run_files::kEpisodes};
}

}  // namespace distill_pipeline
