#include "assistive_sim/bullet_world.hpp"

#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "tracked_pairs_broadphase.hpp"

namespace assistive_sim {
namespace {

btDefaultCollisionConstructionInfo collision_construction_info() {
  btDefaultCollisionConstructionInfo info;
  // Pools sized for one env (tens of colliders, at most a few hundred manifolds) instead of
  // Bullet's 4096 entries each; a full pool falls back to the heap. Allocating and touching the
  // default pools (about 4 MB) took a large part of a reset.
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

// Bullet's default configuration collides spheres with boxes by GJK, which misjudged the distance
// of a 5 mm food sphere to the spoon's 40 mm floor box: 0.5 mm above the middle of the face read
// 6.3 mm along a normal 19 deg off it, so food sank into the floor and some fell through it.
// Free spheres (the particles) therefore collide with boxes by Bullet's exact sphere-box
// algorithm (closest point on the box); the colliders of articulated bodies keep the default.
class ParticleBoxDispatcher final : public btCollisionDispatcher {
 public:
  explicit ParticleBoxDispatcher(btCollisionConfiguration* configuration)
      : btCollisionDispatcher(configuration) {
    box_sphere_.m_swapped = true;
  }

  btCollisionAlgorithm* findAlgorithm(const btCollisionObjectWrapper* body0,
                                      const btCollisionObjectWrapper* body1,
                                      btPersistentManifold* manifold,
                                      ebtDispatcherQueryType query) override {
    if (query == BT_CONTACT_POINT_ALGORITHMS) {
      btCollisionAlgorithmCreateFunc* exact = nullptr;
      if (is_free_sphere(*body0) &&
          body1->getCollisionShape()->getShapeType() == BOX_SHAPE_PROXYTYPE) {
        exact = &sphere_box_;
      } else if (is_free_sphere(*body1) &&
                 body0->getCollisionShape()->getShapeType() == BOX_SHAPE_PROXYTYPE) {
        exact = &box_sphere_;
      }
      if (exact) {
        btCollisionAlgorithmConstructionInfo info;
        info.m_dispatcher1 = this;
        info.m_manifold = manifold;
        return exact->CreateCollisionAlgorithm(info, body0, body1);
      }
    }
    return btCollisionDispatcher::findAlgorithm(body0, body1, manifold, query);
  }

 private:
  static bool is_free_sphere(const btCollisionObjectWrapper& body) {
    return body.getCollisionShape()->getShapeType() == SPHERE_SHAPE_PROXYTYPE &&
           btRigidBody::upcast(body.getCollisionObject()) != nullptr;
  }

  btSphereBoxCollisionAlgorithm::CreateFunc sphere_box_, box_sphere_;
};

}  // namespace

btTransform to_bullet(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     to_bullet(Eigen::Vector3d(pose.translation())));
}

Eigen::Isometry3d from_bullet(const btTransform& pose) {
  const btQuaternion q = pose.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = from_bullet(pose.getOrigin());
  return out;
}

World::World(const WorldConfig& config)
    : config_(config),
      collision_config_(
          std::make_unique<btDefaultCollisionConfiguration>(collision_construction_info())),
      dispatcher_(std::make_unique<ParticleBoxDispatcher>(collision_config_.get())),
      // Not btDbvtBroadphase: its incremental tree optimisation orders nodes by their addresses,
      // so the order of pairs, manifolds and solver rows (and the bits of the result) depended
      // on where malloc placed the nodes, which differs between threads. The all-pairs test is
      // ordered by collider index alone and is cheap for a few dozen colliders.
      broadphase_(std::make_unique<TrackedPairsBroadphase>(config.max_colliders)),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      dynamics_(std::make_unique<btMultiBodyDynamicsWorld>(
          dispatcher_.get(), broadphase_.get(), solver_.get(), collision_config_.get())) {
  if (config.sub_steps < 1) {
    throw std::invalid_argument("WorldConfig.sub_steps: expected >= 1, got " +
                                std::to_string(config.sub_steps));
  }
  dynamics_->setGravity(btVector3(0, 0, 0));
  // One absolute contact threshold (Bullet's gContactBreakingThreshold, 0.02 m) instead of one
  // relative to each shape's size: contacts then start before a 5 mm particle, which falls up to
  // ~12 mm per 0.02 s step, reaches the surface (speculative contacts), so it cannot tunnel.
  dispatcher_->setDispatcherFlags(
      dispatcher_->getDispatcherFlags() &
      ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
  btContactSolverInfo& info = dynamics_->getSolverInfo();
  info.m_numIterations = config.solver_iterations;
  info.m_erp2 = static_cast<btScalar>(config.contact_erp);
  info.m_frictionERP = static_cast<btScalar>(config.friction_erp);
  info.m_linearSlop = static_cast<btScalar>(config.linear_slop);
  info.m_warmstartingFactor = static_cast<btScalar>(config.warm_start);
  info.m_leastSquaresResidualThreshold = static_cast<btScalar>(config.residual_threshold);
  // PyBullet solves each simulation island on its own (batch size 0), so an island whose
  // residual has converged (the robot, a resting bowl) stops iterating while the food goes on.
  // Bullet's default (128) would merge all islands into one batch of 50 iterations.
  info.m_minimumSolverBatchSize = 0;
  // Determinism across runs and thread counts: no randomised constraint order.
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
}

World::~World() {
  for (int i = dynamics_->getNumConstraints() - 1; i >= 0; --i) {
    dynamics_->removeConstraint(dynamics_->getConstraint(i));
  }
  for (int i = dynamics_->getNumMultiBodyConstraints() - 1; i >= 0; --i) {
    dynamics_->removeMultiBodyConstraint(dynamics_->getMultiBodyConstraint(i));
  }
  for (int i = dynamics_->getNumMultibodies() - 1; i >= 0; --i) {
    dynamics_->removeMultiBody(dynamics_->getMultiBody(i));
  }
  for (int i = dynamics_->getNumCollisionObjects() - 1; i >= 0; --i) {
    dynamics_->removeCollisionObject(dynamics_->getCollisionObjectArray()[i]);
  }
}

void World::set_gravity(btMultiBody* body, const Eigen::Vector3d& gravity) {
  for (auto& entry : gravity_overrides_) {
    if (entry.body == body) {
      entry.gravity = to_bullet(gravity);
      return;
    }
  }
  gravity_overrides_.push_back({body, to_bullet(gravity)});
}

void World::step() {
  for (const auto& entry : gravity_overrides_) {
    if (entry.gravity.isZero()) continue;
    entry.body->addBaseForce(entry.body->getBaseMass() * entry.gravity);
    for (int i = 0; i < entry.body->getNumLinks(); ++i) {
      entry.body->addLinkForce(i, entry.body->getLinkMass(i) * entry.gravity);
    }
  }
  const btScalar dt = static_cast<btScalar>(config_.time_step);
  if (config_.sub_steps == 1) {
    dynamics_->stepSimulation(dt, 0, dt);
  } else {
    // PyBullet's numSubSteps: Bullet's fixed internal step dt / sub_steps, sub_steps of them.
    dynamics_->stepSimulation(dt, config_.sub_steps, dt / config_.sub_steps);
  }
}

double World::normal_force_between(int entity_a, int entity_b) const {
  double force = 0.0;
  const int n = dispatcher_->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher_->getInternalManifoldPointer()[m];
    const int e0 = tag_of(*manifold->getBody0()).entity;
    const int e1 = tag_of(*manifold->getBody1()).entity;
    if (!((e0 == entity_a && e1 == entity_b) || (e0 == entity_b && e1 == entity_a))) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      force += manifold->getContactPoint(c).getAppliedImpulse();
    }
  }
  return force / config_.time_step;
}

void World::contacts_between(int entity_a, int entity_b, std::vector<ManifoldContact>& out) const {
  out.clear();
  const int n = dispatcher_->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher_->getInternalManifoldPointer()[m];
    const ColliderTag tag0 = tag_of(*manifold->getBody0());
    const ColliderTag tag1 = tag_of(*manifold->getBody1());
    const bool forward = tag0.entity == entity_a && tag1.entity == entity_b;
    if (!forward && !(tag0.entity == entity_b && tag1.entity == entity_a)) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      ManifoldContact contact{tag0,
                              tag1,
                              point.m_index0,
                              point.m_index1,
                              from_bullet(point.getPositionWorldOnA()),
                              from_bullet(point.getPositionWorldOnB()),
                              point.getDistance()};
      if (!forward) {
        std::swap(contact.a, contact.b);
        std::swap(contact.child_a, contact.child_b);
        std::swap(contact.on_a, contact.on_b);
      }
      out.push_back(contact);
    }
  }
}

void World::tag(btCollisionObject& object, ColliderTag tag) {
  object.setUserIndex(tag.entity);
  object.setUserIndex2(tag.link);
}

ColliderTag World::tag_of(const btCollisionObject& object) {
  return ColliderTag{object.getUserIndex(), object.getUserIndex2()};
}

}  // namespace assistive_sim
