#include "human_model/pose.hpp"

#include <algorithm>
#include <utility>

#include "angles.hpp"
#include "uniform.hpp"

namespace human_model {
namespace {

Eigen::Quaterniond supine_orientation() {  // Euler (-pi/2, 0, 0)
  return Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()));
}

}  // namespace

const Eigen::Vector3d& bed_bathing_base_position() {
  static const Eigen::Vector3d position(-0.15, 0.2, 0.95);  // bed_bathing.py
  return position;
}

const Eigen::Vector3d& arm_manipulation_base_position() {
  static const Eigen::Vector3d position(-0.25, 0.2, 0.95);  // arm_manipulation.py
  return position;
}

Configuration seated_wheelchair_pose(const Body& body, const JointLimits& limits,
                                     std::mt19937_64& rng) {
  Configuration c;
  // human.py init: the default placement in the wheelchair.
  c.base.position = Eigen::Vector3d(0, 0.03, body.params.sex == Sex::kMale ? 0.89 : 0.86);
  c.q = Eigen::VectorXd::Zero(kNumJoints);
  c.q[joint::kRightElbow] = deg(-90);  // feeding.py / drinking.py reset
  c.q[joint::kLeftElbow] = deg(-90);
  c.q[joint::kRightHipX] = deg(-90);
  c.q[joint::kRightKnee] = deg(80);
  c.q[joint::kLeftHipX] = deg(-90);
  c.q[joint::kLeftKnee] = deg(80);
  for (int j : {joint::kHeadX, joint::kHeadY, joint::kHeadZ})
    c.q[j] = deg(uniform(rng, -30.0, 30.0));
  c.q = clamp_to_limits(limits, c.q);
  return c;
}

Configuration supine_bed_pose(const Body& body, const JointLimits& limits,
                              const Eigen::Vector3d& base_position, std::mt19937_64& rng) {
  Configuration c;
  c.base.position = base_position;
  c.base.orientation = supine_orientation();
  c.q = Eigen::VectorXd::Zero(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    if (body.joints[j].type == JointType::kRevolute) c.q[j] = uniform(rng, -0.1, 0.1);
  }
  c.q = clamp_to_limits(limits, c.q);
  return c;
}

void raise_right_arm_for_manipulation(const JointLimits& limits, Eigen::VectorXd& q) {
  check_joint_vector(q, "raise_right_arm_for_manipulation: q");
  // arm_manipulation.py reset
  const std::pair<int, double> targets[] = {{joint::kRightShoulderX, deg(60)},
                                            {joint::kRightShoulderY, deg(-60)},
                                            {joint::kRightElbow, 0.0}};
  for (const auto& [j, angle] : targets) q[j] = std::clamp(angle, limits.lower[j], limits.upper[j]);
}

}  // namespace human_model
