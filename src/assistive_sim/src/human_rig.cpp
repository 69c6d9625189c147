#include "assistive_sim/human_rig.hpp"

#include <human_model/urdf_export.hpp>
#include <sstream>
#include <string>

namespace assistive_sim {
namespace {

/// Hull points of the human head: human_model's unit-sphere OBJ scaled by the semi-axes.
std::vector<Eigen::Vector3d> unit_sphere_points(const Eigen::Vector3d& scale) {
  std::istringstream obj(human_model::unit_sphere_obj(6, 10));
  std::vector<Eigen::Vector3d> points;
  std::string line;
  while (std::getline(obj, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream v(line.substr(2));
    Eigen::Vector3d p;
    v >> p.x() >> p.y() >> p.z();
    points.push_back(scale.cwiseProduct(p));
  }
  return points;
}

}  // namespace

HumanRig HumanRig::load(human_model::Sex sex) {
  HumanRig human;
  human_model::BodyParams params;
  params.sex = sex;
  human.body = human_model::build_body(params);
  human.limits = human_model::nominal_limits(human.body);
  human.description = parse_urdf(
      human_model::to_urdf(human.body),
      [](const std::string&, const Eigen::Vector3d& scale) { return unit_sphere_points(scale); });
  human.joint_of.resize(human_model::kNumJoints);
  human.link_of.resize(human_model::kNumJoints);
  for (int i = 0; i < human_model::kNumJoints; ++i) {
    human.joint_of[i] = human.description.joint_index(human.body.joints[i].name);
    human.link_of[i] = human.description.link_index(human.body.links[i].name);
  }
  human.fcl = std::make_shared<const FclShapes>(human.description);
  return human;
}

void HumanRig::link_poses(const human_model::Configuration& pose,
                          std::vector<Eigen::Isometry3d>& out) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(description.joints.size()));
  for (int i = 0; i < human_model::kNumJoints; ++i) q[joint_of[i]] = pose.q[i];
  assistive_sim::link_poses(description, pose.base.transform(), q, out);
}

Eigen::Vector3d HumanRig::landmark(human_model::Landmark landmark,
                                   const std::vector<Eigen::Isometry3d>& poses) const {
  const human_model::LandmarkDefinition& definition = body.landmark(landmark);
  return poses[description_link(definition.link)] * definition.offset;
}

HumanRigs HumanRigs::load() {
  HumanRigs humans;
  humans.rigs[0] = HumanRig::load(human_model::Sex::kMale);
  humans.rigs[1] = HumanRig::load(human_model::Sex::kFemale);
  return humans;
}

}  // namespace assistive_sim
