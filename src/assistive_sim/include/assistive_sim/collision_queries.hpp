#pragma once
// Geometric predicates on FCL bodies, as Request -> Result pairs (FCL's habit): body-body
// collision (start-pose rejection) and the particle predicates of the pouring tasks (in mouth,
// spilled from the container, touching the human).
#include <Eigen/Core>
#include <vector>

#include "assistive_sim/fcl_body.hpp"

namespace assistive_sim {

struct BodyCollisionRequest {
  const FclBody* a = nullptr;
  const FclBody* b = nullptr;
};

struct BodyCollisionResult {
  bool in_collision = false;
  int link_a = -1;  // first colliding pair found
  int link_b = -1;
  void clear() { *this = BodyCollisionResult(); }
};

/// True when any enabled link of `a` touches or penetrates any enabled link of `b`.
bool collide_bodies(const BodyCollisionRequest& request, BodyCollisionResult& result);

struct ParticleRequest {
  const std::vector<Eigen::Vector3d>* centres = nullptr;  // (n) particle centres, world frame
  const std::vector<bool>* tracked = nullptr;             // (n) particles to test; null: all
  double particle_radius = 0.005;                         // m, Assistive Gym food and water spheres
  Eigen::Vector3d target = Eigen::Vector3d::Zero();       // the mouth, world frame
  double target_radius = 0.03;                            // m, centre within this of the target
  const FclBody* container = nullptr;                     // the spoon or cup
  double spill_distance = 0.1;     // m, surface distance beyond which it spilled
  const FclBody* human = nullptr;  // touch test against it; null: skipped
  /// (n) particles inside the container (drinking.py's cup cylinder): neither at the target nor
  /// spilled this step; null: none.
  const std::vector<bool>* held = nullptr;
};

struct ParticleResult {
  std::vector<bool> at_target;       // (n) not held, centre within target_radius of the target
  std::vector<bool> spilled;         // (n) not held, not at target, farther than spill_distance
  std::vector<bool> touching_human;  // (n) sphere touches the human
  void clear();
};

/// Evaluates the three predicates for every tracked particle (untracked ones read false).
void query_particles(const ParticleRequest& request, ParticleResult& result);

}  // namespace assistive_sim
