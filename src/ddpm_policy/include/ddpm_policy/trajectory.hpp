#pragma once
// One recorded episode, the unit a dataset is made of.
#include <vector>

#include "ddpm_policy/matrix.hpp"

namespace ddpm_policy {

struct Trajectory {
  RowMatrix observations;  ///< (L, Do); row k is the observation before action k
  RowMatrix actions;       ///< (L, Da); row k is the action taken at observation k
};

/// Checks that every trajectory has >= 1 step, matching obs/action row counts, the same Do and Da
/// as the first, and only finite values. `where` prefixes the std::invalid_argument message.
void validate_trajectories(const std::vector<Trajectory>& trajectories, const std::string& where);

/// Validates `trajectories` (as validate_trajectories) and reconciles a config's sizes with
/// them: a 0 takes the data's size, any other value must equal it. `where` prefixes the
/// std::invalid_argument message.
void take_dims_from_data(const std::vector<Trajectory>& trajectories, int& obs_dim, int& action_dim,
                         const std::string& where);

/// All observations (rows) of all trajectories stacked, and the same for actions.
RowMatrix stack_observations(const std::vector<Trajectory>& trajectories);
RowMatrix stack_actions(const std::vector<Trajectory>& trajectories);

}  // namespace ddpm_policy
