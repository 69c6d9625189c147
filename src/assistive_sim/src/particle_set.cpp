#include "assistive_sim/particle_set.hpp"

#include <stdexcept>

namespace assistive_sim {

std::vector<Eigen::Vector3d> grid_points(const Eigen::Vector3d& origin, int per_axis,
                                         const Eigen::Vector3d& spacing,
                                         const Eigen::Vector3d& offset) {
  if (per_axis < 0) {
    throw std::invalid_argument("grid_points: per_axis must be >= 0 (got " +
                                std::to_string(per_axis) + ")");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(per_axis * per_axis * per_axis));
  for (int i = 0; i < per_axis; ++i) {
    for (int j = 0; j < per_axis; ++j) {
      for (int k = 0; k < per_axis; ++k) {
        points.push_back(origin + Eigen::Vector3d(spacing.x() * i + offset.x(),
                                                  spacing.y() * j + offset.y(),
                                                  spacing.z() * k + offset.z()));
      }
    }
  }
  return points;
}

ParticleSet::ParticleSet(World& world, const std::vector<Eigen::Vector3d>& centres,
                         const ParticleOptions& options) {
  if (!options.particle || !options.shape) {
    throw std::invalid_argument("ParticleSet: options.particle and options.shape must be set");
  }
  const std::vector<Shape>& collision = options.particle->collision;
  if (collision.size() != 1 || collision.front().type != ShapeType::kSphere) {
    throw std::invalid_argument("ParticleSet: options.particle must collide as one sphere");
  }
  const double radius = collision.front().radius;
  for (const Eigen::Vector3d& centre : centres) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = centre;
    bodies_.push_back(std::make_unique<RigidBodyInstance>(
        world, *options.particle, options.shape, pose, options.gravity, options.entity,
        options.collision_group, options.collision_mask));
    btRigidBody& body = bodies_.back()->body();
    body.setRollingFriction(static_cast<btScalar>(options.rolling_friction));
    body.setSpinningFriction(static_cast<btScalar>(options.rolling_friction));
    // Contact points farther than one particle radius stay out of the solver: such a speculative
    // row acts only on a particle closing the gap within the step (0.25 m/s for 5 mm). Food
    // against the spoon's panels had about 60 points per step, 40 of them farther than 2 mm and
    // none of those with an impulse in random-action Feeding episodes, all solved 50 times.
    body.setContactProcessingThreshold(static_cast<btScalar>(radius));
  }
  in_world_.assign(centres.size(), true);
  tracked_.assign(centres.size(), true);
  active_.assign(centres.size(), true);
  centres_.resize(centres.size());
}

std::vector<Eigen::Vector3d> ParticleSet::positions() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(bodies_.size());
  for (const auto& body : bodies_) out.push_back(body->position());
  return out;
}

void ParticleSet::place(int i, const Eigen::Vector3d& position) {
  btRigidBody& body = bodies_.at(i)->body();
  btTransform t = body.getWorldTransform();
  t.setOrigin(to_bullet(position));
  body.setWorldTransform(t);
  body.setLinearVelocity(btVector3(0, 0, 0));
}

ParticleEvents ParticleSet::evaluate(ParticleRequest request, double at_target_reward,
                                     double spilled_reward) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) centres_[i] = bodies_[i]->position();
  request.centres = &centres_;
  request.tracked = &in_world_;
  query_particles(request, result_);
  ParticleEvents events;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (tracked_[i] && result_.at_target[i]) {
      events.reward += at_target_reward;
      ++events.arrived;
      events.arrival_speed += bodies_[i]->linear_velocity().norm();
      bodies_[i]->disable();
      in_world_[i] = tracked_[i] = active_[i] = false;
    } else if (tracked_[i] && result_.spilled[i]) {
      events.reward += spilled_reward;
      ++events.spilled;
      tracked_[i] = false;
    }
    if (active_[i] && result_.touching_human[i]) {
      events.hits -= 1.0;
      active_[i] = false;
    }
  }
  at_target_ += events.arrived;
  spilled_ += events.spilled;
  return events;
}

}  // namespace assistive_sim
