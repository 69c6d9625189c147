#pragma once
// An immovable articulated collider: one static Bullet collision object per link, posed from
// forward kinematics (the static human of Feeding, Drinking; furniture). Contacts report the
// link index in their ColliderTag.
#include <memory>
#include <vector>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {

class StaticBody {
 public:
  /// `shapes` must be built from `body` in the URDF link frame and outlive the instance.
  StaticBody(World& world, const BodyDescription& body, const BulletShapes& shapes, int entity,
             int collision_group = 2, int collision_mask = -1);
  ~StaticBody();
  StaticBody(const StaticBody&) = delete;
  StaticBody& operator=(const StaticBody&) = delete;

  /// Moves every link collider to `poses` (one per link, world frame).
  void set_link_poses(const std::vector<Eigen::Isometry3d>& poses);
  /// Lateral friction coefficient of every link (Bullet's default is 0.5, as PyBullet's).
  void set_friction(double friction);

 private:
  World& world_;
  std::vector<std::unique_ptr<btCollisionObject>> colliders_;  // (links) or null
};

/// A single-link collider moved by the caller (Bullet kinematic object): contacts see the velocity
/// of its last move. The spoon's food-holding proxy follows the robot's spoon link with it.
class KinematicBody {
 public:
  /// `shape` is in the link's URDF frame and must outlive the body.
  KinematicBody(World& world, btCollisionShape* shape, const Eigen::Isometry3d& pose, int entity,
                int collision_group, int collision_mask);
  ~KinematicBody();
  KinematicBody(const KinematicBody&) = delete;
  KinematicBody& operator=(const KinematicBody&) = delete;

  /// The pose the body moves to during the next step.
  void move_to(const Eigen::Isometry3d& pose);

 private:
  World& world_;
  btDefaultMotionState motion_;
  std::unique_ptr<btRigidBody> body_;
};

/// A free rigid body (single link) under its own gravity: the bowl and food particles.
class RigidBodyInstance {
 public:
  RigidBodyInstance(World& world, const LinkDescription& link, btCollisionShape* shape_in_com,
                    const Eigen::Isometry3d& pose, const Eigen::Vector3d& gravity, int entity,
                    int collision_group = 8, int collision_mask = -1);
  ~RigidBodyInstance();
  RigidBodyInstance(const RigidBodyInstance&) = delete;
  RigidBodyInstance& operator=(const RigidBodyInstance&) = delete;

  btRigidBody& body() { return *body_; }
  Eigen::Vector3d position() const;
  Eigen::Vector3d linear_velocity() const;
  /// Takes the body out of the world: it keeps its last pose but no longer moves or touches.
  void disable();

 private:
  World& world_;
  Eigen::Isometry3d com_in_link_;
  std::unique_ptr<btRigidBody> body_;
  bool in_world_ = true;
};

}  // namespace assistive_sim
