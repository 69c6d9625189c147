// Links distill_pipeline (and through it assistive_sim, eval, ddpm_policy, ppo, nn_core) from its
// install space: loads every task's shipped quick preset and steps each task's env once with it.
#include <cstdio>

#include <assistive_sim/env.hpp>
#include <distill_pipeline/cli.hpp>
#include <distill_pipeline/pipeline_config.hpp>

int main() {
  for (const std::string& task : distill_pipeline::known_tasks()) {
    const distill_pipeline::PipelineConfig config = distill_pipeline::load_pipeline_config(
        distill_pipeline::preset_path(distill_pipeline::default_config_dir(), task, "quick"));
    assistive_sim::Env env = assistive_sim::Env::make(task, distill_pipeline::env_config(config));
    env.reset(config.seed);
    assistive_sim::StepResult result;
    env.step(Eigen::VectorXd::Zero(env.action_size()), result);
    std::printf("consumer_pipeline: %s quick preset, PPO %lld steps, obs %d, reward %.3f\n",
                task.c_str(), static_cast<long long>(config.ppo.total_timesteps),
                env.observation_size(), result.reward);
  }
}
