#include "ddpm_policy/trajectory.hpp"

#include <stdexcept>
#include <string>

namespace ddpm_policy {
namespace {

RowMatrix stack(const std::vector<Trajectory>& trajectories, RowMatrix Trajectory::*field) {
  Eigen::Index rows = 0;
  for (const Trajectory& trajectory : trajectories) rows += (trajectory.*field).rows();
  const Eigen::Index cols = trajectories.empty() ? 0 : (trajectories.front().*field).cols();
  RowMatrix stacked(rows, cols);
  Eigen::Index row = 0;
  for (const Trajectory& trajectory : trajectories) {
    const RowMatrix& part = trajectory.*field;
    stacked.middleRows(row, part.rows()) = part;
    row += part.rows();
  }
  return stacked;
}

}  // namespace

void validate_trajectories(const std::vector<Trajectory>& trajectories, const std::string& where) {
  if (trajectories.empty()) throw std::invalid_argument(where + ": no trajectories");
  const Eigen::Index obs_dim = trajectories.front().observations.cols();
  const Eigen::Index action_dim = trajectories.front().actions.cols();
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory& trajectory = trajectories[i];
    const std::string name = where + ": trajectory " + std::to_string(i);
    if (trajectory.observations.rows() < 1) throw std::invalid_argument(name + " has no steps");
    if (trajectory.observations.rows() != trajectory.actions.rows()) {
      throw std::invalid_argument(name + " has " + std::to_string(trajectory.observations.rows()) +
                                  " observations but " + std::to_string(trajectory.actions.rows()) +
                                  " actions; expected one action per observation");
    }
    if (trajectory.observations.cols() != obs_dim || trajectory.actions.cols() != action_dim ||
        obs_dim < 1 || action_dim < 1) {
      throw std::invalid_argument(name + ": expected obs_dim " + std::to_string(obs_dim) +
                                  " and action_dim " + std::to_string(action_dim) +
                                  " (both >= 1), got " +
                                  std::to_string(trajectory.observations.cols()) + " and " +
                                  std::to_string(trajectory.actions.cols()));
    }
    if (!trajectory.observations.allFinite() || !trajectory.actions.allFinite()) {
      throw std::invalid_argument(name + " contains NaN or infinity");
    }
  }
}

RowMatrix stack_observations(const std::vector<Trajectory>& trajectories) {
  return stack(trajectories, &Trajectory::observations);
}

RowMatrix stack_actions(const std::vector<Trajectory>& trajectories) {
  return stack(trajectories, &Trajectory::actions);
}

void take_dims_from_data(const std::vector<Trajectory>& trajectories, int& obs_dim,
                         int& action_dim, const std::string& where) {
  validate_trajectories(trajectories, where);
  const int data_obs_dim = static_cast<int>(trajectories.front().observations.cols());
  const int data_action_dim = static_cast<int>(trajectories.front().actions.cols());
  if (obs_dim == 0) obs_dim = data_obs_dim;
  if (action_dim == 0) action_dim = data_action_dim;
  if (obs_dim != data_obs_dim || action_dim != data_action_dim) {
    throw std::invalid_argument(where + ": config expects obs_dim " + std::to_string(obs_dim) +
                                " and action_dim " + std::to_string(action_dim) +
                                ", the trajectories have " + std::to_string(data_obs_dim) +
                                " and " + std::to_string(data_action_dim));
  }
}

}  // namespace ddpm_policy
