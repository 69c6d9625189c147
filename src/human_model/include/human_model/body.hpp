#pragma once
// The immutable description of the human body (the "model" of the Pinocchio model/data split):
// links with their shapes and inertia, joints with axes and limits, landmarks and bathing targets.
// Built once by build_body() and shared read-only by every env.
#include <Eigen/Geometry>
#include <string>
#include <variant>
#include <vector>

#include "human_model/body_params.hpp"
#include "human_model/joint_index.hpp"

namespace human_model {

/// A capsule along the shape frame's z axis: a cylinder of `length` capped by two half-spheres.
struct Capsule {
  double radius = 0.0;
  double length = 0.0;  // of the cylinder part, as PyBullet's createCollisionShape(height=...)
};
struct Sphere {
  double radius = 0.0;
};
/// An ellipsoid with semi-axes along the shape frame's x, y, z (the head).
struct Ellipsoid {
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();
};
using Geometry = std::variant<Capsule, Sphere, Ellipsoid>;

struct Shape {
  std::string name;  // e.g. "right_upperarm"
  Geometry geometry;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  bool collides = true;  // false: visual only (the elbow sphere)
};

struct Link {
  std::string name;
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // centre of mass in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, in link-frame axes (kg m^2)
  std::vector<Shape> shapes;
};

enum class JointType { kRevolute, kFixed };

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent = kBaseLink;  // link index (kBaseLink for the chest); the child is link `index`
  Eigen::Vector3d origin =
      Eigen::Vector3d::Zero();                      // child frame in the parent frame (no rotation)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the child (= parent) axes
  double lower = 0.0, upper = 0.0;                  // rad, nominal (limit_scale 1)
};

/// Named points of the body (reference section 3.2 and the task files).
enum class Landmark {
  kChest,          // base frame origin
  kHead,           // link 23 origin
  kMouth,          // head frame + (0, -0.11, 0.03) male, (0, -0.10, 0.03) female
  kStomach,        // link 24 origin
  kWaist,          // link 27 origin
  kRightShoulder,  // link 5 origin
  kRightElbow,     // link 7 origin
  kRightWrist,     // link 9 origin
};
constexpr int kNumLandmarks = 8;
const char* to_string(Landmark landmark);

struct LandmarkDefinition {
  Landmark landmark = Landmark::kChest;
  int link = kBaseLink;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in the link frame
};

/// A bathing target point on the surface of the right upper arm or forearm capsule.
struct TargetPoint {
  int link = link::kRightUpperArm;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the link frame
};

struct Body {
  BodyParams params;
  double total_mass = 0.0;                    // kg, base included
  Link base;                                  // the chest
  std::vector<Link> links;                    // kNumJoints, PyBullet order
  std::vector<Joint> joints;                  // kNumJoints; joints[i] moves links[i]
  std::vector<LandmarkDefinition> landmarks;  // kNumLandmarks, indexed by Landmark
  std::vector<TargetPoint> bathing_targets;   // upper-arm points first, then forearm points

  const Link& link(int index) const { return index == kBaseLink ? base : links.at(index); }
  const LandmarkDefinition& landmark(Landmark l) const { return landmarks.at(static_cast<int>(l)); }
  /// Index of the joint (= child link) named `name`; throws std::invalid_argument.
  int joint_index(const std::string& name) const;
  /// Index of the link named `name` (kBaseLink for "chest"); throws std::invalid_argument.
  int link_index(const std::string& name) const;
};

/// Builds the body of reference section 3 for `params` (validated; throws std::invalid_argument).
Body build_body(const BodyParams& params);

}  // namespace human_model
