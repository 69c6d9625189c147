// Stage ddpm: fit the diffusion policy on D_succ (Algorithm, steps 4-5), resuming from
// ddpm/checkpoint.safetensors when an earlier run was interrupted.
#include "ddpm_policy/training.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "nn_core/threads.hpp"

namespace distill_pipeline {

std::vector<std::string> run_ddpm_stage(const StageContext& context) {
  const TrajectoryDataset successes =
      read_trajectory_dataset(context.run.path(run_files::kSuccesses));
  ddpm_policy::TrainRequest request;
  request.config = context.config.ddpm;  // obs_dim and action_dim 0: taken from the data
  request.trajectories = learner_trajectories(successes);
  request.output_dir = context.run.path(run_files::kDdpmDir).string();
  request.resume = true;
  request.stop_after_epoch = context.request.interrupt_ddpm_after_epoch;
  request.progress = &context.log;
  const nn_core::ScopedNumThreads threads(context.config.ddpm_threads);
  const ddpm_policy::TrainResult result = ddpm_policy::train(request);
  if (result.state.epoch < context.config.ddpm.epochs) {
    throw Interrupted("ddpm: interrupted after epoch " + std::to_string(result.state.epoch));
  }
  return {run_files::kDdpmCheckpoint, run_files::kDdpmLoss};
}

}  // namespace distill_pipeline
