#include "assistive_sim/collision_queries.hpp"

#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <limits>
#include <stdexcept>

namespace assistive_sim {
namespace {

bool objects_collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

/// Surface distance between `sphere` and the closest object of `body`, or +infinity when every
/// object's box is farther than `max_distance`.
double distance_to_body(const fcl::CollisionObjectd& sphere, const FclBody& body,
                        double max_distance) {
  double best = std::numeric_limits<double>::infinity();
  fcl::AABBd query = sphere.getAABB();
  query.expand(Eigen::Vector3d::Constant(max_distance));
  for (const auto& entry : body.objects()) {
    if (!body.link_enabled(entry.link) || !query.overlap(entry.object.getAABB())) continue;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    const double d = fcl::distance(&sphere, &entry.object, request, result);
    best = std::min(best, d);
    if (best <= 0) break;
  }
  return best;
}

}  // namespace

bool collide_bodies(const BodyCollisionRequest& request, BodyCollisionResult& result) {
  if (!request.a || !request.b) {
    throw std::invalid_argument("collide_bodies: request.a and request.b must be set");
  }
  result.clear();
  for (const auto& a : request.a->objects()) {
    if (!request.a->link_enabled(a.link)) continue;
    for (const auto& b : request.b->objects()) {
      if (!request.b->link_enabled(b.link)) continue;
      if (objects_collide(a.object, b.object)) {
        result.in_collision = true;
        result.link_a = a.link;
        result.link_b = b.link;
        return true;
      }
    }
  }
  return false;
}

void ParticleResult::clear() {
  at_target.clear();
  spilled.clear();
  touching_human.clear();
}

void query_particles(const ParticleRequest& request, ParticleResult& result) {
  if (!request.centres || !request.container) {
    throw std::invalid_argument(
        "query_particles: request.centres and request.container must be set");
  }
  const std::size_t n = request.centres->size();
  if (request.tracked && request.tracked->size() != n) {
    throw std::invalid_argument("query_particles: tracked: wrong size: expected " +
                                std::to_string(n) + ", got " +
                                std::to_string(request.tracked->size()));
  }
  if (request.held && request.held->size() != n) {
    throw std::invalid_argument("query_particles: held: wrong size: expected " +
                                std::to_string(n) + ", got " +
                                std::to_string(request.held->size()));
  }
  result.at_target.assign(n, false);
  result.spilled.assign(n, false);
  result.touching_human.assign(n, false);
  auto geometry = std::make_shared<fcl::Sphered>(request.particle_radius);
  fcl::CollisionObjectd sphere(geometry);
  for (std::size_t i = 0; i < n; ++i) {
    if (request.tracked && !(*request.tracked)[i]) continue;
    const Eigen::Vector3d& c = (*request.centres)[i];
    sphere.setTranslation(c);
    sphere.computeAABB();
    const bool in_container = request.held && (*request.held)[i];
    if (in_container) {
      // neither delivered nor spilled
    } else if ((c - request.target).norm() < request.target_radius) {
      result.at_target[i] = true;
    } else {
      result.spilled[i] = distance_to_body(sphere, *request.container, request.spill_distance) >
                          request.spill_distance;
    }
    if (request.human) result.touching_human[i] = distance_to_body(sphere, *request.human, 0) <= 0;
  }
}

}  // namespace assistive_sim
