#include "ddpm_policy/window_dataset.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ddpm_policy {

WindowDataset::WindowDataset(const std::vector<Trajectory>& trajectories, const WindowShape& shape)
    : shape_(shape) {
  if (shape.obs_steps < 1 || shape.horizon < shape.obs_steps || shape.pad_before < 0 ||
      shape.pad_after < 0) {
    throw std::invalid_argument(
        "WindowDataset: need 1 <= obs_steps <= horizon and non-negative padding (got obs_steps " +
        std::to_string(shape.obs_steps) + ", horizon " + std::to_string(shape.horizon) +
        ", pad_before " + std::to_string(shape.pad_before) + ", pad_after " +
        std::to_string(shape.pad_after) + ")");
  }
  validate_trajectories(trajectories, "WindowDataset");
  observations_ = stack_observations(trajectories);
  actions_ = stack_actions(trajectories);
  Eigen::Index offset = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const int length = static_cast<int>(trajectories[i].actions.rows());
    offsets_.push_back(offset);
    lengths_.push_back(length);
    offset += length;
    const int last_start = length - shape.horizon + shape.pad_after;
    for (int start = -shape.pad_before; start <= last_start; ++start) {
      windows_.push_back({static_cast<int>(i), start});
    }
  }
  if (windows_.empty()) {
    throw std::invalid_argument("WindowDataset: no trajectory is long enough for a window of " +
                                std::to_string(shape.horizon) + " steps with pad_before " +
                                std::to_string(shape.pad_before) + " and pad_after " +
                                std::to_string(shape.pad_after));
  }
}

void WindowDataset::gather(const std::vector<int>& indices, RowMatrix& obs,
                           RowMatrix& actions) const {
  const auto batch = static_cast<Eigen::Index>(indices.size());
  obs.resize(batch * shape_.obs_steps, observations_.cols());
  actions.resize(batch * shape_.horizon, actions_.cols());
  for (Eigen::Index b = 0; b < batch; ++b) {
    const int index = indices[b];
    if (index < 0 || index >= size()) {
      throw std::invalid_argument("WindowDataset::gather: index " + std::to_string(index) +
                                  " outside [0, " + std::to_string(size()) + ")");
    }
    const Window& window = windows_[index];
    const int last = lengths_[window.trajectory] - 1;
    const Eigen::Index base = offsets_[window.trajectory];
    for (int k = 0; k < shape_.horizon; ++k) {
      const Eigen::Index row = base + std::clamp(window.start + k, 0, last);
      actions.row(b * shape_.horizon + k) = actions_.row(row);
      if (k < shape_.obs_steps) obs.row(b * shape_.obs_steps + k) = observations_.row(row);
    }
  }
}

}  // namespace ddpm_policy
