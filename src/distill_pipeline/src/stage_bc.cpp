// Stage bc: the MLP behaviour-cloning baseline on the same D_succ as the diffusion policy. A
// config without a bc section skips it. It checkpoints after every epoch
// (bc/checkpoint.safetensors, removed once the policy is written) and an interrupted bc stage
// continues from there.
#include <sstream>

#include "ddpm_policy/mlp_bc.hpp"
#include "distill_pipeline/stages.hpp"
#include "distill_pipeline/trajectory_dataset.hpp"
#include "eval/atomic_file.hpp"
#include "nn_core/threads.hpp"

namespace distill_pipeline {

std::vector<std::string> run_bc_stage(const StageContext& context) {
  if (!context.config.bc) {
    context.log << "[bc] no bc section in the config: no MLP BC baseline" << std::endl;
    return {};
  }
  ddpm_policy::MlpBcTrainRequest request;
  request.config = *context.config.bc;  // obs_dim and action_dim 0: taken from the data
  request.trajectories =
      learner_trajectories(read_trajectory_dataset(context.run.path(run_files::kSuccesses)));
  request.progress = &context.log;
  const std::filesystem::path checkpoint = context.run.path(run_files::kBcCheckpoint);
  std::filesystem::create_directories(checkpoint.parent_path());
  request.checkpoint_path = checkpoint.string();
  request.stop_after_epoch = context.request.interrupt_bc_after_epoch;
  const nn_core::ScopedNumThreads threads(context.config.bc_threads);
  const ddpm_policy::MlpBcTrainResult result = ddpm_policy::train_mlp_bc(request);
  if (static_cast<int>(result.epoch_losses.size()) < context.config.bc->epochs) {
    throw Interrupted("bc: interrupted after epoch " + std::to_string(result.epoch_losses.size()));
  }
  result.policy.save(context.run.path(run_files::kBcPolicy).string());
  std::ostringstream loss;
  loss << "epoch,loss\n";
  for (std::size_t e = 0; e < result.epoch_losses.size(); ++e) {
    loss << e + 1 << ',' << result.epoch_losses[e] << '\n';
  }
  eval::write_file_atomically(context.run.path(run_files::kBcLoss), loss.str());
  std::filesystem::remove(checkpoint);
  return {run_files::kBcPolicy, run_files::kBcLoss};
}

}  // namespace distill_pipeline
