#pragma once
// Forward kinematics of the body: world frames of the base and every link for a placement and a
// joint vector, and the landmarks and bathing targets in world coordinates. State lives in Data
// (one per env or thread); the Body stays const.
#include <Eigen/Geometry>
#include <vector>

#include "human_model/body.hpp"

namespace human_model {

/// Where the base (chest) link frame is in the world.
struct Placement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d transform() const;
};

/// A full configuration: base placement and joint positions.
struct Configuration {
  Placement base;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kNumJoints);  // (kNumJoints) rad; q[24] is ignored
};

struct Data {
  explicit Data(const Body& body);

  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // written by forward_kinematics
  std::vector<Eigen::Isometry3d> link_poses;  // (kNumJoints) world frames; forward_kinematics
  bool kinematics_valid = false;              // set by forward_kinematics

  /// World frame of link `index` (kBaseLink for the chest); std::logic_error before
  /// forward_kinematics.
  const Eigen::Isometry3d& frame(int index) const;
};

/// Throws std::invalid_argument unless q has kNumJoints finite entries.
void check_joint_vector(const Eigen::VectorXd& q, const char* what);

/// Fills data.base_pose and data.link_poses; returns data.link_poses.
const std::vector<Eigen::Isometry3d>& forward_kinematics(const Body& body, Data& data,
                                                         const Configuration& configuration);

/// World position of `landmark` from the last forward_kinematics.
Eigen::Vector3d landmark_position(const Body& body, const Data& data, Landmark landmark);

/// World positions of every bathing target, in body.bathing_targets order; `out` is resized.
void bathing_targets_world(const Body& body, const Data& data, std::vector<Eigen::Vector3d>& out);

}  // namespace human_model
