#pragma once
// The food or water of the pouring tasks: a grid of small spheres under gravity, and the
// per-particle bookkeeping of feeding.py / drinking.py (delivered to the mouth, spilled, hit the
// person), evaluated with the FCL predicates of collision_queries.hpp.
#include <memory>
#include <vector>

#include "assistive_sim/collision_queries.hpp"
#include "assistive_sim/static_body.hpp"

namespace assistive_sim {

/// Points origin + (spacing.x i + offset.x, spacing.y j + offset.y, spacing.z k + offset.z) for
/// i, j, k in [0, per_axis), k varying fastest (the spawn loops of feeding.py and drinking.py).
std::vector<Eigen::Vector3d> grid_points(const Eigen::Vector3d& origin, int per_axis,
                                         const Eigen::Vector3d& spacing,
                                         const Eigen::Vector3d& offset);

struct ParticleOptions {
  const LinkDescription* particle = nullptr;  // mass and inertia (props::particle)
  btCollisionShape* shape = nullptr;          // in the COM frame, outlives the set
  Eigen::Vector3d gravity{0, 0, -9.81};       // env.py world gravity
  int entity = -1;
  int collision_group = 16;
  int collision_mask = -1;
  double rolling_friction = 0.0;  // rolling and spinning; 0 in Assistive Gym
};

/// What one evaluate() found, summed over the particles whose status changed this step.
struct ParticleEvents {
  double reward = 0.0;         // at_target_reward per arrival + spilled_reward per spill
  int arrived = 0;             // particles that reached the target this step
  int spilled = 0;             // particles that spilled this step
  double arrival_speed = 0.0;  // sum of the arrivals' speeds, m/s (food_velocities preference)
  double hits = 0.0;           // -1 per particle touching the human for the first time
};

class ParticleSet {
 public:
  /// Adds one sphere per entry of `centres` (world) to `world`, at rest, in that order.
  ParticleSet(World& world, const std::vector<Eigen::Vector3d>& centres,
              const ParticleOptions& options);
  ParticleSet(const ParticleSet&) = delete;
  ParticleSet& operator=(const ParticleSet&) = delete;

  int size() const { return static_cast<int>(bodies_.size()); }
  RigidBodyInstance& particle(int i) { return *bodies_.at(i); }
  std::vector<Eigen::Vector3d> positions() const;
  /// Moves particle `i` to `position` with zero velocity (constructed states in tests).
  void place(int i, const Eigen::Vector3d& position);

  /// Totals since construction.
  int at_target() const { return at_target_; }
  int spilled() const { return spilled_; }

  /// One step of the reward bookkeeping. Fills request.centres and request.tracked itself (the
  /// particles still in the world); the caller sets target, radii, container and human.
  /// A particle at the target is rewarded, counted, its speed recorded and it leaves the world;
  /// a spilled one is rewarded and counted once and stays; a particle still in the world that
  /// touches the human gives -1 once.
  ParticleEvents evaluate(ParticleRequest request, double at_target_reward, double spilled_reward);

 private:
  std::vector<std::unique_ptr<RigidBodyInstance>> bodies_;
  std::vector<bool> in_world_;  // not yet delivered (tested by the predicates)
  std::vector<bool> tracked_;   // neither delivered nor spilled (can still change status)
  std::vector<bool> active_;    // can still score a hit on the human
  std::vector<Eigen::Vector3d> centres_;
  ParticleResult result_;
  int at_target_ = 0, spilled_ = 0;
};

}  // namespace assistive_sim
