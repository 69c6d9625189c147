#pragma once
// Reads trajectories from the pipeline's HDF5 dataset files (robomimic layout:
// data/demo_N/{obs (L, Do), actions (L, Da), rewards, dones}, attribute `success` per demo).
#include <string>
#include <vector>

#include "ddpm_policy/trajectory.hpp"

namespace ddpm_policy {

struct Hdf5ReadRequest {
  std::string path;              ///< the .hdf5 file
  bool successful_only = false;  ///< keep only demos whose `success` attribute is nonzero
};

/// Demos in increasing N. Throws std::invalid_argument naming the file and the demo or dataset
/// that is missing, mis-shaped or unreadable.
std::vector<Trajectory> read_hdf5_trajectories(const Hdf5ReadRequest& request);

}  // namespace ddpm_policy
