#include "assistive_sim/static_body.hpp"

#include <stdexcept>

namespace assistive_sim {

StaticBody::StaticBody(World& world, const BodyDescription& body, const BulletShapes& shapes,
                       int entity, int collision_group, int collision_mask)
    : world_(world) {
  colliders_.resize(body.links.size());
  for (std::size_t l = 0; l < body.links.size(); ++l) {
    btCollisionShape* shape = shapes.link(static_cast<int>(l));
    if (!shape) continue;
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    // Inactive, as Bullet makes every static rigid body it adds: the dispatcher then skips pairs
    // of two static colliders (human links, wheelchair, ground), which overlap but can never
    // exchange impulses, instead of running their narrowphase every step.
    object->setActivationState(ISLAND_SLEEPING);
    World::tag(*object, ColliderTag{entity, static_cast<int>(l)});
    world.dynamics().addCollisionObject(object.get(), collision_group, collision_mask);
    colliders_[l] = std::move(object);
  }
}

StaticBody::~StaticBody() {
  for (auto& object : colliders_) {
    if (object) world_.dynamics().removeCollisionObject(object.get());
  }
}

void StaticBody::set_link_poses(const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.size() != colliders_.size()) {
    throw std::invalid_argument("StaticBody::set_link_poses: poses: wrong size: expected " +
                                std::to_string(colliders_.size()) + ", got " +
                                std::to_string(poses.size()));
  }
  for (std::size_t l = 0; l < colliders_.size(); ++l) {
    if (!colliders_[l]) continue;
    colliders_[l]->setWorldTransform(to_bullet(poses[l]));
    world_.dynamics().updateSingleAabb(colliders_[l].get());
  }
}

void StaticBody::set_friction(double friction) {
  for (auto& object : colliders_) {
    if (object) object->setFriction(static_cast<btScalar>(friction));
  }
}

KinematicBody::KinematicBody(World& world, btCollisionShape* shape, const Eigen::Isometry3d& pose,
                             int entity, int collision_group, int collision_mask)
    : world_(world), motion_(to_bullet(pose)) {
  btRigidBody::btRigidBodyConstructionInfo info(0, &motion_, shape);
  body_ = std::make_unique<btRigidBody>(info);
  body_->setCollisionFlags(body_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  body_->setActivationState(DISABLE_DEACTIVATION);
  World::tag(*body_, ColliderTag{entity, 0});
  world.dynamics().addRigidBody(body_.get(), collision_group, collision_mask);
}

KinematicBody::~KinematicBody() {
  world_.dynamics().removeRigidBody(body_.get());
}

void KinematicBody::move_to(const Eigen::Isometry3d& pose) {
  motion_.setWorldTransform(to_bullet(pose));
}

RigidBodyInstance::RigidBodyInstance(World& world, const LinkDescription& link,
                                     btCollisionShape* shape_in_com, const Eigen::Isometry3d& pose,
                                     const Eigen::Vector3d& gravity, int entity,
                                     int collision_group, int collision_mask)
    : world_(world), com_in_link_(link.com_frame) {
  if (!shape_in_com) {
    throw std::invalid_argument("RigidBodyInstance: link '" + link.name + "' has no collision");
  }
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(link.mass), nullptr,
                                                shape_in_com, to_bullet(link.principal_inertia));
  info.m_startWorldTransform = to_bullet(pose * link.com_frame);
  body_ = std::make_unique<btRigidBody>(info);
  body_->setFlags(body_->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  World::tag(*body_, ColliderTag{entity, 0});
  world.dynamics().addRigidBody(body_.get(), collision_group, collision_mask);
  body_->setGravity(to_bullet(gravity));
  body_->setActivationState(DISABLE_DEACTIVATION);
  // Continuous collision: a swept-sphere test when a step moves the body more than its radius.
  btVector3 centre;
  btScalar radius = 0;
  shape_in_com->getBoundingSphere(centre, radius);
  body_->setCcdMotionThreshold(radius);
  body_->setCcdSweptSphereRadius(0.9f * radius);
}

RigidBodyInstance::~RigidBodyInstance() {
  if (in_world_) world_.dynamics().removeRigidBody(body_.get());
}

Eigen::Vector3d RigidBodyInstance::position() const {
  return (from_bullet(body_->getWorldTransform()) * com_in_link_.inverse()).translation();
}

Eigen::Vector3d RigidBodyInstance::linear_velocity() const {
  return from_bullet(body_->getLinearVelocity());
}

void RigidBodyInstance::disable() {
  if (!in_world_) return;
  world_.dynamics().removeRigidBody(body_.get());
  in_world_ = false;
}

}  // namespace assistive_sim
