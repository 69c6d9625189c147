#pragma once
// The Bullet world of one env: a btMultiBodyDynamicsWorld with PyBullet's solver settings,
// world gravity zero and per-body gravity applied explicitly, and contact-force queries by
// entity (the owner id every collider carries in its user index).
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "assistive_sim/body_description.hpp"

namespace assistive_sim {

struct WorldConfig {
  double time_step = 0.02;           // s per physics step (Assistive Gym setTimeStep)
  int solver_iterations = 50;        // PyBullet default, kept by Feeding
  int sub_steps = 1;                 // internal steps of time_step / sub_steps per step()
                                     // (PyBullet numSubSteps; Drinking uses 4)
  double contact_erp = 0.08;         // PyBullet contact ERP2
  double friction_erp = 0.2;         // PyBullet friction ERP
  double linear_slop = 1e-5;         // PyBullet linearSlop
  double warm_start = 0.1;           // PyBullet warm-starting factor
  double residual_threshold = 1e-7;  // PyBullet least-squares residual threshold
  int max_colliders = 512;           // capacity of the broadphase (Feeding uses about 60)
};

/// Tags of colliders: `entity` names the owning body (task-defined ids), `link` its link index.
struct ColliderTag {
  int entity = -1;
  int link = -1;
};

/// One point of Bullet's persistent contact manifolds after the last step (what PyBullet's
/// getContactPoints returns), oriented from the collider of entity a to that of entity b.
struct ManifoldContact {
  ColliderTag a, b;
  int child_a = -1, child_b = -1;  // index of the touching child shape in a compound, else -1
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero(), on_b = Eigen::Vector3d::Zero();  // world
  double distance = 0.0;  // m, signed: < 0 penetrating; points are kept up to Bullet's contact
                          // breaking threshold, so a few small positive distances remain
};

class World {
 public:
  explicit World(const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  btMultiBodyDynamicsWorld& dynamics() { return *dynamics_; }
  const btMultiBodyDynamicsWorld& dynamics() const { return *dynamics_; }
  const WorldConfig& config() const { return config_; }

  /// Registers a multibody to receive m * g on every link and base before each step.
  void set_gravity(btMultiBody* body, const Eigen::Vector3d& gravity);

  /// Advances one time step: per-body gravity, then Bullet's solver in config().sub_steps internal
  /// steps. As in PyBullet, motor impulse bounds and reported contact forces use time_step.
  void step();

  /// Sum over contact points (after the last step) of the normal force, N, between colliders of
  /// entity `a` and colliders of entity `b`.
  double normal_force_between(int entity_a, int entity_b) const;

  /// Every manifold point (after the last step) between colliders of entity `a` and colliders of
  /// entity `b`, a's side first, in manifold order. Overwrites `out`.
  void contacts_between(int entity_a, int entity_b, std::vector<ManifoldContact>& out) const;

  static void tag(btCollisionObject& object, ColliderTag tag);
  static ColliderTag tag_of(const btCollisionObject& object);

 private:
  WorldConfig config_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btSimpleBroadphase> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> dynamics_;
  struct GravityOverride {
    btMultiBody* body;
    btVector3 gravity;
  };
  std::vector<GravityOverride> gravity_overrides_;
};

btTransform to_bullet(const Eigen::Isometry3d& pose);
Eigen::Isometry3d from_bullet(const btTransform& pose);
inline btVector3 to_bullet(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline Eigen::Vector3d from_bullet(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

}  // namespace assistive_sim
