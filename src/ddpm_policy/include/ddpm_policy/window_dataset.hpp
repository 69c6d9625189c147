#pragma once
// Training windows (To observations, Tp actions) cut from trajectories with Diffusion Policy's
// padding (common/sampler.py): a window may start pad_before steps before an episode and end
// pad_after steps after it; missing frames repeat the episode's first or last frame.
#include <vector>

#include "ddpm_policy/matrix.hpp"
#include "ddpm_policy/trajectory.hpp"

namespace ddpm_policy {

struct WindowShape {
  int obs_steps = 2;   ///< To observation rows kept per window
  int horizon = 16;    ///< Tp action rows per window
  int pad_before = 1;  ///< DP: To - 1
  int pad_after = 7;   ///< DP: Ta - 1
};

class WindowDataset {
 public:
  /// Where a window lies: step `start` (possibly negative) of trajectory `trajectory`.
  struct Window {
    int trajectory;
    int start;
  };

  /// Copies the trajectories (already normalised if the caller wants normalised windows).
  /// Throws std::invalid_argument if they are invalid or yield no window at all.
  WindowDataset(const std::vector<Trajectory>& trajectories, const WindowShape& shape);

  int size() const { return static_cast<int>(windows_.size()); }
  const std::vector<Window>& windows() const { return windows_; }
  const WindowShape& shape() const { return shape_; }
  int obs_dim() const { return static_cast<int>(observations_.cols()); }
  int action_dim() const { return static_cast<int>(actions_.cols()); }

  /// Writes the windows `indices` as a batch: obs (B*To, Do) and actions (B*Tp, Da), resized.
  void gather(const std::vector<int>& indices, RowMatrix& obs, RowMatrix& actions) const;

 private:
  WindowShape shape_;
  RowMatrix observations_;             // all trajectories stacked
  RowMatrix actions_;                  // all trajectories stacked
  std::vector<Eigen::Index> offsets_;  // first stacked row of each trajectory
  std::vector<int> lengths_;           // steps of each trajectory
  std::vector<Window> windows_;
};

}  // namespace ddpm_policy
