// Stage ddpm: fit the diffusion policy on D_succ (Algorithm, steps 4-5), resuming from
// ddpm/checkpoint.safetensors when an earlier run was interrupted.
#include "ddpm_policy/training.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"

namespace distill_pipeline {

namespace {

ddpm_policy::RowMatrix rows(const std::vector<float>& values, std::size_t length,
                            std::size_t width) {
  return Eigen::Map<const ddpm_policy::RowMatrix>(values.data(), static_cast<Eigen::Index>(length),
                                                  static_cast<Eigen::Index>(width));
}

}  // namespace

std::vector<std::string> run_ddpm_stage(const StageContext& context) {
  const TrajectoryDataset successes =
      read_trajectory_dataset(context.run.path(run_files::kSuccesses));
  ddpm_policy::TrainRequest request;
  request.config = context.config.ddpm;  // obs_dim and action_dim 0: taken from the data
  for (const ppo::Trajectory& t : successes.trajectories) {
    request.trajectories.push_back(
        {rows(t.observations, t.length(), t.obs_dim), rows(t.actions, t.length(), t.act_dim)});
  }
  request.output_dir = context.run.path(run_files::kDdpmDir).string();
  request.resume = true;
  request.stop_after_epoch = context.request.interrupt_ddpm_after_epoch;
  request.progress = &context.log;
  const ddpm_policy::TrainResult result = ddpm_policy::train(request);
  if (result.state.epoch < context.config.ddpm.epochs) {
    throw Interrupted("ddpm: interrupted after epoch " + std::to_string(result.state.epoch));
  }
  return {run_files::kDdpmCheckpoint, run_files::kDdpmLoss};
}

}  // namespace distill_pipeline
