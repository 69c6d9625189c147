#pragma once
// Trajectory datasets as HDF5 files in robomimic's layout, readable with h5py:
//   data/                 attributes total (int64, sum of num_samples), env_args (JSON text)
//   data/demo_N/obs       (L, obs_dim) float32, observation before each action
//   data/demo_N/actions   (L, act_dim) float32, the action as applied
//   data/demo_N/rewards   (L) float32
//   data/demo_N/dones     (L) uint8, 1 on the last step
//   data/demo_N           attributes success (uint8), seed (uint64), num_samples (int64),
//                         terminated (uint8)
#include <filesystem>
#include <string>
#include <vector>

#include "ddpm_policy/trajectory.hpp"
#include "ppo/trajectory.hpp"

namespace distill_pipeline {

struct TrajectoryDataset {
  std::string env_args;  // JSON: {"env_name", "type", "env_kwargs"} as robomimic stores it
  std::vector<ppo::Trajectory> trajectories;  // demo_0, demo_1, ... in this order
};

/// Writes `dataset` to `path` atomically (a temporary sibling, then rename). Throws
/// std::invalid_argument for inconsistent trajectories (empty, or sizes that disagree with
/// obs_dim / act_dim / length) and std::runtime_error naming the path if HDF5 fails.
void write_trajectory_dataset(const std::filesystem::path& path, const TrajectoryDataset& dataset);

/// Reads a file written by write_trajectory_dataset (final_observation and env_index are not
/// stored and come back empty / 0). Throws std::invalid_argument naming the file and the group,
/// dataset or attribute that is missing or mis-shaped.
TrajectoryDataset read_trajectory_dataset(const std::filesystem::path& path);

/// The observations and actions of every trajectory as the offline learners (the diffusion
/// policy, the MLP BC baseline) take them.
std::vector<ddpm_policy::Trajectory> learner_trajectories(const TrajectoryDataset& dataset);

}  // namespace distill_pipeline
