#pragma once
// A dynamic articulated body in a World, instantiated from a shared BodyDescription, with
// PyBullet-equivalent position motors on chosen joints.
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {

struct MultiBodyOptions {
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // URDF root frame in the world
  bool fixed_base = true;
  double linear_damping = 0.04;   // PyBullet's btMultiBody default
  double angular_damping = 0.04;  // PyBullet's btMultiBody default
  double massless_link_mass =
      1e-3;         // kg given to links without <inertial> (Featherstone needs m > 0)
  int entity = -1;  // ColliderTag entity of every link collider
  // Hinges (revolute or continuous joints) built rigid at the given angle (joint index, rad): no
  // degree of freedom, no motor or limit rows; their position reads back as that angle.
  std::vector<std::pair<int, double>> welded_joints;
  int collision_group = 1;
  int collision_mask = -1;
};

class MultiBodyInstance {
 public:
  /// `shapes` must be built from `body` in the centre-of-mass frame and outlive the instance.
  MultiBodyInstance(World& world, const BodyDescription& body, const BulletShapes& shapes,
                    const MultiBodyOptions& options);
  ~MultiBodyInstance();
  MultiBodyInstance(const MultiBodyInstance&) = delete;
  MultiBodyInstance& operator=(const MultiBodyInstance&) = delete;

  const BodyDescription& description() const { return body_; }
  btMultiBody& multibody() { return *multibody_; }

  /// Retags the collider of `link` (e.g. a welded tool that counts as its own entity).
  void set_link_entity(int link, int entity);

  /// Sets the positions of the given joints with zero velocity (like resetJointState); welded
  /// joints keep their angle.
  void reset_joints(const std::vector<int>& joints, const Eigen::VectorXd& positions);
  /// Positions of the given joints; writes into `out` (resized).
  void joint_positions(const std::vector<int>& joints, Eigen::VectorXd& out) const;
  double joint_position(int joint) const;
  double joint_velocity(int joint) const;

  /// PyBullet POSITION_CONTROL on `joints`: each step a velocity row kp * (q* - q) / dt with
  /// |impulse| <= max_force * dt; targets are clamped to the URDF limits. Persists until changed.
  /// Throws std::invalid_argument for a welded joint.
  void set_position_targets(const std::vector<int>& joints, const Eigen::VectorXd& targets,
                            double kp, double max_force);

  /// World pose of a link's URDF frame (valid after a step or reset).
  Eigen::Isometry3d link_pose(int link) const;
  /// World linear velocity of a link's centre of mass.
  Eigen::Vector3d link_linear_velocity(int link);

 private:
  void update_transforms();
  bool is_welded(int joint) const { return !std::isnan(welded_angle_[joint]); }

  World& world_;
  const BodyDescription& body_;
  std::unique_ptr<btMultiBody> multibody_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;  // (links) or null
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;       // (joints) or null
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::vector<Eigen::Isometry3d> com_in_link_;               // (links)
  std::vector<double> welded_angle_;                         // (joints) NaN unless welded
  std::vector<btVector3> scratch_omega_, scratch_velocity_;  // (links + 1)
  btAlignedObjectArray<btQuaternion> scratch_world_to_local_;
  btAlignedObjectArray<btVector3> scratch_local_origin_;
};

}  // namespace assistive_sim
