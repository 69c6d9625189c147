#include "assistive_sim/multibody_instance.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace assistive_sim {
namespace {

btQuaternion to_bullet_rotation(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// The island a joint row of `link` is solved in. Bullet takes it from the collider of the link or
// of its parent; where neither has one (the human's massless joint links between two hinges) it is
// -1, and btMultiBodyInplaceSolverIslandCallback drops the row: the joint's limit and motor did
// nothing. Every dynamic link collider of a multibody shares one island, so any of them will do.
int island_of(const btMultiBody& body, int link) {
  const btMultiBodyLinkCollider* own =
      link < 0 ? body.getBaseCollider() : body.getLink(link).m_collider;
  if (own && own->getIslandTag() >= 0) return own->getIslandTag();
  for (int l = 0; l < body.getNumLinks(); ++l) {
    const btMultiBodyLinkCollider* collider = body.getLink(l).m_collider;
    if (collider && collider->getIslandTag() >= 0) return collider->getIslandTag();
  }
  return -1;
}

/// A joint constraint (limit or motor) solved in its body's island even on collider-less links.
template <class Constraint>
class BodyIslandConstraint final : public Constraint {
 public:
  using Constraint::Constraint;
  int getIslandIdA() const override { return island_of(*this->m_bodyA, this->m_linkA); }
  int getIslandIdB() const override { return getIslandIdA(); }
};

}  // namespace

MultiBodyInstance::MultiBodyInstance(World& world, const BodyDescription& body,
                                     const BulletShapes& shapes, const MultiBodyOptions& options)
    : world_(world), body_(body) {
  const int num_links = static_cast<int>(body.joints.size());
  auto mass_of = [&](const LinkDescription& link) {
    return link.mass > 0 ? link.mass : options.massless_link_mass;
  };
  auto inertia_of = [&](const LinkDescription& link) {
    const Eigen::Vector3d i = link.mass > 0
                                  ? link.principal_inertia
                                  : Eigen::Vector3d::Constant(1e-6 * options.massless_link_mass);
    return to_bullet(Eigen::Vector3d(i.cwiseMax(1e-9)));
  };
  welded_angle_.assign(body.joints.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& [joint, angle] : options.welded_joints) {
    const bool hinge = joint >= 0 && joint < num_links &&
                       (body.joints[joint].type == JointType::kRevolute ||
                        body.joints[joint].type == JointType::kContinuous);
    if (!hinge || !std::isfinite(angle)) {
      throw std::invalid_argument("MultiBodyInstance: welded_joints: joint " +
                                  std::to_string(joint) + " of '" + body.name +
                                  "' is no hinge or its angle is not finite");
    }
    welded_angle_[joint] = angle;
  }
  const LinkDescription& root = body.links[0];
  multibody_ = std::make_unique<btMultiBody>(num_links, options.fixed_base ? 0.0 : mass_of(root),
                                             inertia_of(root), options.fixed_base, false);
  multibody_->setBaseWorldTransform(to_bullet(options.base_pose * root.com_frame));
  for (int j = 0; j < num_links; ++j) {
    const JointDescription& joint = body.joints[j];
    const LinkDescription& child = body.links[j + 1];
    const Eigen::Isometry3d& parent_com = body.links[joint.parent_link].com_frame;
    const Eigen::Isometry3d& child_com = child.com_frame;
    const bool welded = is_welded(j);
    const Eigen::Matrix3d at_weld =
        welded ? Eigen::AngleAxisd(welded_angle_[j], joint.axis).toRotationMatrix()
               : Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d parent_to_child =
        parent_com.linear().transpose() * joint.origin.linear() * at_weld * child_com.linear();
    const btQuaternion rot_parent_to_this = to_bullet_rotation(parent_to_child.transpose());
    const btVector3 parent_com_to_pivot =
        to_bullet(Eigen::Vector3d(parent_com.inverse() * joint.origin.translation()));
    const btVector3 pivot_to_com =
        to_bullet(Eigen::Vector3d(child_com.linear().transpose() * child_com.translation()));
    const btVector3 axis = to_bullet(Eigen::Vector3d(child_com.linear().transpose() * joint.axis));
    const int parent = joint.parent_link - 1;
    switch (welded ? JointType::kFixed : joint.type) {
      case JointType::kFixed:
        multibody_->setupFixed(j, mass_of(child), inertia_of(child), parent, rot_parent_to_this,
                               parent_com_to_pivot, pivot_to_com);
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        multibody_->setupRevolute(j, mass_of(child), inertia_of(child), parent, rot_parent_to_this,
                                  axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case JointType::kPrismatic:
        multibody_->setupPrismatic(j, mass_of(child), inertia_of(child), parent, rot_parent_to_this,
                                   axis, parent_com_to_pivot, pivot_to_com, true);
        break;
    }
  }
  multibody_->finalizeMultiDof();
  multibody_->setLinearDamping(static_cast<btScalar>(options.linear_damping));
  multibody_->setAngularDamping(static_cast<btScalar>(options.angular_damping));
  multibody_->setHasSelfCollision(false);
  // PyBullet bodies never sleep unless loaded with URDF_ENABLE_SLEEPING; a sleeping robot would
  // ignore new motor targets.
  multibody_->setCanSleep(false);
  world.dynamics().addMultiBody(multibody_.get());

  colliders_.resize(body.links.size());
  for (std::size_t l = 0; l < body.links.size(); ++l) {
    btCollisionShape* shape = shapes.link(static_cast<int>(l));
    if (!shape) continue;
    const int bullet_link = static_cast<int>(l) - 1;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_.get(), bullet_link);
    collider->setCollisionShape(shape);
    World::tag(*collider, ColliderTag{options.entity, static_cast<int>(l)});
    world.dynamics().addCollisionObject(collider.get(), options.collision_group,
                                        options.collision_mask);
    if (bullet_link < 0) {
      multibody_->setBaseCollider(collider.get());
    } else {
      multibody_->getLink(bullet_link).m_collider = collider.get();
    }
    colliders_[l] = std::move(collider);
  }

  motors_.resize(body.joints.size());
  for (int j = 0; j < num_links; ++j) {
    const JointDescription& joint = body.joints[j];
    if (joint.type == JointType::kRevolute && joint.has_limits && !is_welded(j)) {
      limits_.push_back(std::make_unique<BodyIslandConstraint<btMultiBodyJointLimitConstraint>>(
          multibody_.get(), j, static_cast<btScalar>(joint.lower),
          static_cast<btScalar>(joint.upper)));
      world.dynamics().addMultiBodyConstraint(limits_.back().get());
    }
  }
  scratch_omega_.resize(body.links.size());
  scratch_velocity_.resize(body.links.size());
  update_transforms();
}

MultiBodyInstance::~MultiBodyInstance() {
  btMultiBodyDynamicsWorld& dynamics = world_.dynamics();
  for (auto& motor : motors_) {
    if (motor) dynamics.removeMultiBodyConstraint(motor.get());
  }
  for (auto& limit : limits_) dynamics.removeMultiBodyConstraint(limit.get());
  for (auto& collider : colliders_) {
    if (collider) dynamics.removeCollisionObject(collider.get());
  }
  dynamics.removeMultiBody(multibody_.get());
}

void MultiBodyInstance::set_link_entity(int link, int entity) {
  if (link < 0 || link >= static_cast<int>(colliders_.size()) || !colliders_[link]) {
    throw std::invalid_argument("set_link_entity: link " + std::to_string(link) + " of '" +
                                body_.name + "' has no collider");
  }
  World::tag(*colliders_[link], ColliderTag{entity, link});
}

void MultiBodyInstance::reset_joints(const std::vector<int>& joints,
                                     const Eigen::VectorXd& positions) {
  if (positions.size() != static_cast<Eigen::Index>(joints.size())) {
    throw std::invalid_argument("reset_joints: positions: wrong size: expected " +
                                std::to_string(joints.size()) + ", got " +
                                std::to_string(positions.size()));
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (is_welded(joints[i])) continue;
    multibody_->setJointPos(joints[i], static_cast<btScalar>(positions[i]));
    multibody_->setJointVel(joints[i], 0);
  }
  update_transforms();
}

void MultiBodyInstance::joint_positions(const std::vector<int>& joints,
                                        Eigen::VectorXd& out) const {
  out.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) out[i] = joint_position(joints[i]);
}

double MultiBodyInstance::joint_position(int joint) const {
  return is_welded(joint) ? welded_angle_[joint] : multibody_->getJointPos(joint);
}

double MultiBodyInstance::joint_velocity(int joint) const {
  return is_welded(joint) ? 0.0 : multibody_->getJointVel(joint);
}

void MultiBodyInstance::set_position_targets(const std::vector<int>& joints,
                                             const Eigen::VectorXd& targets, double kp,
                                             double max_force) {
  if (targets.size() != static_cast<Eigen::Index>(joints.size())) {
    throw std::invalid_argument("set_position_targets: targets: wrong size: expected " +
                                std::to_string(joints.size()) + ", got " +
                                std::to_string(targets.size()));
  }
  const btScalar max_impulse = static_cast<btScalar>(max_force * world_.config().time_step);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const int j = joints[i];
    const JointDescription& joint = body_.joints.at(j);
    if (is_welded(j)) {
      throw std::invalid_argument("set_position_targets: joint '" + joint.name + "' of '" +
                                  body_.name + "' is welded");
    }
    double target = targets[i];
    if (joint.has_limits) target = std::clamp(target, joint.lower, joint.upper);
    auto& motor = motors_[j];
    if (!motor) {
      motor = std::make_unique<BodyIslandConstraint<btMultiBodyJointMotor>>(multibody_.get(), j, 0,
                                                                            max_impulse);
      world_.dynamics().addMultiBodyConstraint(motor.get());
    }
    motor->setMaxAppliedImpulse(max_impulse);
    motor->setVelocityTarget(0, 1);  // kd = 1: the velocity terms cancel, as in PyBullet
    motor->setPositionTarget(static_cast<btScalar>(target), static_cast<btScalar>(kp));
  }
}

Eigen::Isometry3d MultiBodyInstance::link_pose(int link) const {
  const btTransform com = link == 0 ? multibody_->getBaseWorldTransform()
                                    : multibody_->getLink(link - 1).m_cachedWorldTransform;
  return from_bullet(com) * body_.links[link].com_frame.inverse();
}

Eigen::Vector3d MultiBodyInstance::link_linear_velocity(int link) {
  multibody_->compTreeLinkVelocities(scratch_omega_.data(), scratch_velocity_.data());
  // compTreeLinkVelocities reports each velocity in its own (centre-of-mass) frame.
  const btTransform com = link == 0 ? multibody_->getBaseWorldTransform()
                                    : multibody_->getLink(link - 1).m_cachedWorldTransform;
  return from_bullet(com.getBasis() * scratch_velocity_[link]);
}

void MultiBodyInstance::update_transforms() {
  multibody_->forwardKinematics(scratch_world_to_local_, scratch_local_origin_);
  multibody_->updateCollisionObjectWorldTransforms(scratch_world_to_local_, scratch_local_origin_);
}

}  // namespace assistive_sim
