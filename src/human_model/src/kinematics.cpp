#include "human_model/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace human_model {

Eigen::Isometry3d Placement::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = position;
  t.linear() = orientation.normalized().toRotationMatrix();
  return t;
}

Data::Data(const Body& body) : link_poses(body.links.size(), Eigen::Isometry3d::Identity()) {}

const Eigen::Isometry3d& Data::frame(int index) const {
  if (!kinematics_valid) {
    throw std::logic_error("human_model::Data: link frames read before forward_kinematics()");
  }
  return index == kBaseLink ? base_pose : link_poses.at(index);
}

void check_joint_vector(const Eigen::VectorXd& q, const char* what) {
  if (q.size() != kNumJoints) {
    throw std::invalid_argument(std::string(what) + ": wrong size: expected " +
                                std::to_string(kNumJoints) + " (kNumJoints), got " +
                                std::to_string(q.size()));
  }
  for (int i = 0; i < kNumJoints; ++i) {
    if (!std::isfinite(q[i])) {
      throw std::invalid_argument(std::string(what) + ": entry " + std::to_string(i) +
                                  " is not finite");
    }
  }
}

const std::vector<Eigen::Isometry3d>& forward_kinematics(const Body& body, Data& data,
                                                         const Configuration& configuration) {
  check_joint_vector(configuration.q, "forward_kinematics: q");
  data.base_pose = configuration.base.transform();
  data.link_poses.resize(body.links.size(), Eigen::Isometry3d::Identity());
  // Parents precede children in PyBullet order, so one pass suffices.
  for (int i = 0; i < kNumJoints; ++i) {
    const Joint& joint = body.joints[i];
    const Eigen::Isometry3d& parent =
        joint.parent == kBaseLink ? data.base_pose : data.link_poses[joint.parent];
    Eigen::Isometry3d& pose = data.link_poses[i];  // bottom row stays (0 0 0 1) from Data()
    pose.translation() = parent.translation() + parent.linear() * joint.origin;
    if (joint.type == JointType::kRevolute) {
      pose.linear() =
          parent.linear() * Eigen::AngleAxisd(configuration.q[i], joint.axis).toRotationMatrix();
    } else {
      pose.linear() = parent.linear();
    }
  }
  data.kinematics_valid = true;
  return data.link_poses;
}

Eigen::Vector3d landmark_position(const Body& body, const Data& data, Landmark landmark) {
  const LandmarkDefinition& definition = body.landmark(landmark);
  return data.frame(definition.link) * definition.offset;
}

void bathing_targets_world(const Body& body, const Data& data, std::vector<Eigen::Vector3d>& out) {
  out.resize(body.bathing_targets.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const TargetPoint& target = body.bathing_targets[i];
    out[i] = data.frame(target.link) * target.position;
  }
}

}  // namespace human_model
