#pragma once
// The bed scene of Bed Bathing and Arm Manipulation (assistive_gym.md §2.3, §2.4): a static bed
// and nightstand as simple documented geometry, and the supine person dropped onto the bed under
// low gravity with motors off until it comes to rest (bed_bathing.py reset), then frozen.
//
// Settling runs in a World of its own (ground, bed, the person as a free multibody), so no
// solver or contact state of the settling reaches the task's world; the task then builds the
// person as static colliders at the settled link poses (or, for Arm Manipulation, as a multibody
// at the settled configuration).
#include <memory>
#include <random>
#include <vector>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/bullet_world.hpp"
#include "assistive_sim/multibody_instance.hpp"
#include "assistive_sim/static_body.hpp"

namespace assistive_sim {

namespace props {

/// The bed (bed.urdf's bed_single mesh at scale 1.1, measured from its collision hulls) in its own
/// frame, origin on the floor below the middle of the bed, length along y (head end +y):
/// a mattress 2.005 m long (y in [-1.07, 0.935]) with a flat top at z = 0.76 m for |x| <= 0.367
/// and rounded long edges measured from the hulls at the arm's place (y ~ 0.3): the top falls to
/// 0.72 at |x| = 0.42, 0.66 at 0.48 and 0.59 at 0.513, the side, then straight down to the frame;
/// a solid frame block 1.034 x 2.2 m from z = 0.14 to 0.56 under it; a pillow 0.76 x 0.58 m,
/// 6 cm thick on the mattress at y in [0.35, 0.93] (top z 0.82; the mesh's pillow is a 10 cm
/// mound); a headboard (1.16 m high) at y = +1.138 and a footboard (0.54 m) at y = -1.138, each
/// 6 cm thick. No legs: the frame block reaches the floor region the legs occupy.
BodyDescription bed();

/// The nightstand (nightstand.obj at scale 0.275, one convex hull: a box) in its own frame,
/// origin on the floor: 0.55 x 0.578 x 0.673 m, centred at (0, -0.0125, 0.3365).
BodyDescription nightstand();

}  // namespace props

/// Every constant of the scene, with its source. The defaults are Bed Bathing's.
struct BedSceneConfig {
  Eigen::Vector3d bed_position{-0.1, 0.0, 0.0};  // furniture.py 'bed'
  double bed_friction = 5.0;                     // bed_bathing.py set_friction (ArmManip: 5, 0.3)
  /// Chest (base) position before settling: bed_bathing.py; ArmManipulation uses (-0.25, 0.2,
  /// 0.95).
  Eigen::Vector3d human_base_position{-0.15, 0.2, 0.95};
  double settle_gravity = -1.0;  // m/s^2, world gravity while settling (bed_bathing.py)
  int settle_steps = 100;        // stepSimulation calls of 0.02 s
  /// Nightstand origin before the robot's base offset is added (bed_bathing.py: (-0.9, 0.7, 0);
  /// ArmManipulation (-1.2, 0.7, 0)); bed tasks add the base-placement offset to it.
  Eigen::Vector3d nightstand_anchor{-0.9, 0.7, 0.0};
};

/// Where the scene's colliders go: entity ids (ColliderTag) and collision filtering.
struct BedSceneTags {
  int ground_entity = -1;
  int furniture_entity = -1;  // bed and nightstand
  int human_entity = -1;
  int static_group = 2;
  int static_mask = -1;
  int human_group = 4;
  int human_mask = -1;
};

/// The read-only furniture descriptions, shared by every env of a bed task.
struct BedFurniture {
  BodyDescription ground, bed, nightstand;
  static std::shared_ptr<const BedFurniture> make();
};

/// Per-env Bullet shapes of the furniture (URDF frame, static), built once per env.
struct BedFurnitureShapes {
  explicit BedFurnitureShapes(const BedFurniture& furniture);
  BulletShapes ground, bed, nightstand;
};

/// Static ground, bed and (optionally) nightstand in a world.
class BedFurnitureInstance {
 public:
  BedFurnitureInstance(World& world, const BedFurniture& furniture,
                       const BedFurnitureShapes& shapes, const BedSceneConfig& config,
                       const BedSceneTags& tags);
  /// Adds the nightstand at config.nightstand_anchor + `offset` (the robot base offset).
  void add_nightstand(const Eigen::Vector3d& offset);
  void set_bed_friction(double friction);
  bool has_nightstand() const { return nightstand_ != nullptr; }
  const Eigen::Isometry3d& bed_pose() const { return bed_pose_; }
  const Eigen::Isometry3d& nightstand_pose() const { return nightstand_pose_; }

 private:
  World& world_;
  const BedFurniture& furniture_;
  const BedFurnitureShapes& shapes_;
  BedSceneConfig config_;
  BedSceneTags tags_;
  Eigen::Isometry3d bed_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d nightstand_pose_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<StaticBody> ground_, bed_, nightstand_;
};

/// Where the person came to rest: the free base (the description's root link, the chest) and
/// every joint (description joint order), plus the world pose of every description link.
struct SettledHuman {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;                          // (description joints)
  std::vector<Eigen::Isometry3d> link_poses;  // (description links) world
};

/// The settling world: ground, bed and the person as a free multibody (motors off, joint limits
/// on, self-collision off), under config.settle_gravity. Arm Manipulation steps it further after
/// changing the friction and arm motors; Bed Bathing just calls settle_supine_human().
class BedSettling {
 public:
  /// `human_com_shapes` are the human description's shapes in the centre-of-mass frame;
  /// `base_pose` places the root link, `q` has one entry per description joint.
  BedSettling(const BedFurniture& furniture, const BedFurnitureShapes& shapes,
              const BedSceneConfig& config, const BodyDescription& human,
              const BulletShapes& human_com_shapes, const Eigen::Isometry3d& base_pose,
              const Eigen::VectorXd& q);
  ~BedSettling();
  BedSettling(const BedSettling&) = delete;
  BedSettling& operator=(const BedSettling&) = delete;

  World& world() { return *world_; }
  MultiBodyInstance& human() { return *human_; }
  BedFurnitureInstance& furniture() { return *furniture_; }
  /// Sets the gravity on the person (m/s^2, z).
  void set_gravity(double gravity_z);
  /// Runs `steps` world steps of 0.02 s.
  void step(int steps);
  /// Reads the person's current base, joints and link poses.
  void read(SettledHuman& out) const;

 private:
  std::unique_ptr<World> world_;
  std::unique_ptr<BedFurnitureInstance> furniture_;
  std::unique_ptr<MultiBodyInstance> human_;
};

/// bed_bathing.py reset: the person at `base_pose` / `q` (the supine pose with its seeded joint
/// offsets, e.g. human_model::supine_bed_pose mapped to description joints) falls onto the bed for
/// config.settle_steps steps at config.settle_gravity with motors off; returns where it rests.
void settle_supine_human(const BedFurniture& furniture, const BedFurnitureShapes& shapes,
                         const BedSceneConfig& config, const BodyDescription& human,
                         const BulletShapes& human_com_shapes, const Eigen::Isometry3d& base_pose,
                         const Eigen::VectorXd& q, SettledHuman& out);

}  // namespace assistive_sim
