#pragma once
// The person of every task: human_model's male and female bodies as collider descriptions (URDF
// through parse_urdf, FCL shapes), the maps between human_model's joint/link indices and the
// description's, posing by forward kinematics, and landmark positions (mouth, elbow, ...).
#include <human_model/body.hpp>
#include <human_model/joint_limits.hpp>
#include <human_model/kinematics.hpp>
#include <memory>
#include <random>
#include <vector>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/fcl_body.hpp"

namespace assistive_sim {

/// One person's read-only description, shared by every env of a task.
struct HumanRig {
  /// Builds the body of `sex` with nominal parameters; the head is a convex hull of an ellipsoid.
  static HumanRig load(human_model::Sex sex);

  human_model::Body body;
  human_model::JointLimits limits;  // nominal (§3.2); impairments scale a copy
  BodyDescription description;
  std::vector<int> joint_of;  // (kNumJoints) description joint index of human_model joint i
  std::vector<int> link_of;   // (kNumJoints) description link index of human_model link i
  std::shared_ptr<const FclShapes> fcl;

  /// Description link index of a human_model link (kBaseLink, the chest, is link 0).
  int description_link(int human_link) const {
    return human_link == human_model::kBaseLink ? 0 : link_of[human_link];
  }
  /// World pose of every description link for `pose` (resizes `out`).
  void link_poses(const human_model::Configuration& pose,
                  std::vector<Eigen::Isometry3d>& out) const;
  /// World position of `landmark` given the link poses written by link_poses().
  Eigen::Vector3d landmark(human_model::Landmark landmark,
                           const std::vector<Eigen::Isometry3d>& poses) const;
};

/// Both people, index 0 male, 1 female (Assistive Gym draws one per reset).
struct HumanRigs {
  static HumanRigs load();
  HumanRig rigs[2];
  /// The index of the person of an episode: male or female with probability 1/2 (one draw).
  static int draw(std::mt19937_64& rng) { return std::bernoulli_distribution(0.5)(rng) ? 0 : 1; }
};

/// Per-env collision objects of one person: Bullet shapes (URDF link frames, for StaticBody) and
/// an FCL body for the predicates.
struct HumanColliders {
  explicit HumanColliders(const HumanRig& rig) : bullet(rig.description, false), fcl(rig.fcl) {}
  BulletShapes bullet;
  FclBody fcl;
};

}  // namespace assistive_sim
