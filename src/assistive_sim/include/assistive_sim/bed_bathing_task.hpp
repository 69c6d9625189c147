#pragma once
// Assistive Gym's BedBathingJaco-v1 (assistive_gym.md §2.3): a person lies on the bed; the Jaco,
// placed beside the bed by the base-pose search, carries a wiper and must wipe the bathing target
// points on the person's right upper arm and forearm with its cloth.
#include <human_model/impairment.hpp>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "assistive_sim/base_placement.hpp"
#include "assistive_sim/bed_scene.hpp"
#include "assistive_sim/bed_task_episode.hpp"
#include "assistive_sim/human_preferences.hpp"
#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/impairment.hpp"
#include "assistive_sim/robot_rig.hpp"
#include "assistive_sim/task.hpp"

namespace assistive_sim {

/// The cloth's whole touching patch on an arm capsule (body_contact_points): the capsule's axis
/// sampled every `spacing`, each sample's capsule-radius sphere within `gap` of the cloth box
/// giving its point nearest the box. Bullet's solver holds a pressed cloth at the surface, to
/// within about a millimetre, rather than inside it.
struct ContactPatch {
  double spacing = 0.01;  // m
  double gap = 0.002;     // m, a cloth-arm gap that still counts as touching
};

/// Where the cloth's contacts with the person, which clean the targets, come from.
enum class ClothContactSource {
  /// The reference's own: PyBullet's getContactPoints(wiper, human, link 1), i.e. the points of
  /// Bullet's persistent cloth-person contact manifolds (at most 4 per shape pair, one new point
  /// per step, kept while they stay within the breaking threshold), here read from the task's
  /// own Bullet world, those within BedBathingConfig::cloth_contact_distance.
  kManifold,
  /// FCL's points where the cloth box overlaps the person's shapes (penetration only).
  kOverlap,
  /// The cloth's whole touching patch on an arm capsule (ContactPatch), far more generous.
  kPatch,
};

/// Every constant of the task, with its source.
struct BedBathingConfig {
  RobotGains gains;              // jaco.py defaults (kp 0.05, force 1): bed_bathing.py sets none
  double finger_opening = 1.10;  // rad, §4.3 wiper
  // Unset: each wiper link's inertia is its collision box's, as PyBullet's loadURDF without
  // URDF_USE_INERTIA_FROM_FILE (tool.py) computes it; set: this ixx = iyy = izz in kg m^2 for
  // each link (wiper.urdf's 1, the default from 2026-12-20 to 2026-12-21).
  std::optional<double> wiper_urdf_link_inertia;
  BedSceneConfig bed;  // bed_bathing.py scene: its defaults are Bed Bathing's
  // Start pose and base search (§2.3)
  Eigen::Vector3d start_position{-0.6, 0.2, 1.0};  // end effector, world
  double start_jitter = 0.05;                      // m, U(+-) per axis
  int base_candidates = 50;
  // Impairment 'random': none, limits, weakness or tremor. Limits scale the joint limits of the
  // pose; weakness changes nothing here; a tremor shakes the right arm (joints 0-9) by
  // U(+-10 deg) about its settled pose, moved kinematically by the motor's unloaded response
  // (kp of `gains`, as bed_bathing.py's kp 0.05; impairment.hpp).
  std::vector<human_model::ImpairmentKind> impairments = {
      human_model::ImpairmentKind::kNone, human_model::ImpairmentKind::kLimits,
      human_model::ImpairmentKind::kWeakness, human_model::ImpairmentKind::kTremor};
  double wipe_radius = 0.025;  // m, a target within this of a cloth contact is cleaned
  // How the cloth's contacts with the person are found (docs/results.md, Bed Bathing: PPO at
  // 2 M steps succeeds on 35 % with the patch, 1 % with overlaps only; the paper: 2 %).
  ClothContactSource cloth_contact_source = ClothContactSource::kManifold;
  // kManifold: a manifold point counts up to this distance, PyBullet's contact breaking
  // threshold for the cloth link (Bullet's relative threshold, 0.02 x the shape's angular motion
  // disc: 0.02 x 0.0493 m, the half diagonal of the 0.09 x 0.04 x 0.005 m box).
  double cloth_contact_distance = 0.001;  // m
  int cloth_contacts = 8;            // kOverlap, kPatch: FCL contact points asked per shape pair
  ContactPatch cloth_contact_patch;  // kPatch
  // config.ini [bed_bathing]
  double distance_weight = 1.0;
  double action_weight = 0.01;
  double wiping_reward_weight = 5.0;    // per target cleaned
  double task_success_threshold = 0.3;  // share of the targets cleaned
  HumanPreferenceWeights preferences;   // config.ini [human_preferences]

  /// Targets to clean for success: ceil(threshold x targets), 39 of 129 (male), 28 of 91.
  int success_count(int targets) const;
};

/// Observation layout (indices into the 24-d vector, robot base frame; §1.5).
struct BedBathingObservation {
  static constexpr int kClothPose = 0;  // cloth (wiper link 1) position (3), quaternion x y z w (4)
  static constexpr int kJoints = 7;     // Jaco joints 1..7, wrapped to [-pi, pi)
  static constexpr int kShoulder = 14;  // right shoulder (human link 5) position
  static constexpr int kElbow = 17;     // right elbow (link 7) position
  static constexpr int kWrist = 20;     // right wrist (link 9) position
  static constexpr int kToolForce = 23;  // wiper contact normal force with anything, N
  static constexpr int kSize = 24;
};

/// What one step measured, from which its reward terms follow.
struct BedBathingMeasures {
  double tool_distance = 0.0;       // m, signed wiper-person distance (< 0 penetrating)
  double action_norm = 0.0;         // |a| of the unclipped action
  int targets_cleaned = 0;          // targets cleaned this step
  double end_effector_speed = 0.0;  // m/s
  double robot_force = 0.0;         // N, robot arm on the person (the non-target force)
  double tool_force = 0.0;          // N, wiper on the person
};

/// bed_bathing.py's reward as weighted terms: "distance", "action", "wiping" and the five
/// human-preference terms. Written into `terms` (cleared first).
void bed_bathing_reward_terms(const BedBathingConfig& config, const BedBathingMeasures& measures,
                              std::vector<RewardTerm>& terms);

/// The wiping predicate on given contact points: marks every uncleaned target within `radius` of
/// any of `contacts` (the code does not ask which human link was touched) and returns how many
/// it marked. `cleaned` has one entry per target. Throws std::invalid_argument on a size mismatch
/// or a radius <= 0.
int clean_targets(const std::vector<Eigen::Vector3d>& contacts,
                  const std::vector<Eigen::Vector3d>& targets, double radius,
                  std::vector<bool>& cleaned);

/// Contact points (world) of `cloth` on `human`, overwriting `out`: FCL's contact points of
/// overlapping shapes, at most `max_per_pair` per shape pair (one for a box and a capsule). With a
/// `patch`, a box of the cloth meeting a capsule of the person (the arm) gives the whole touching
/// patch instead (ContactPatch). Throws std::invalid_argument on max_per_pair < 1, a patch
/// spacing <= 0 or a patch gap < 0.
void body_contact_points(const FclBody& cloth, const FclBody& human, int max_per_pair,
                         const std::optional<ContactPatch>& patch,
                         std::vector<Eigen::Vector3d>& out);

/// The cloth's contact points on the person from the manifold points between the tool (side a)
/// and the person (side b), overwriting `out`: the person's side of every point on the tool's
/// child shape `cloth_child` within `max_distance` (PyBullet getContactPoints' positionOnB for
/// the cloth link), except those on the person's link `base_link`: bed_bathing.py skips contacts
/// with the body's base (the chest, PyBullet link -1). Throws std::invalid_argument on
/// max_distance < 0.
void manifold_cloth_points(const std::vector<ManifoldContact>& tool_person, int cloth_child,
                           int base_link, double max_distance, std::vector<Eigen::Vector3d>& out);

/// Signed distance between two FCL bodies: the smallest surface distance, or minus the deepest
/// penetration when they overlap (PyBullet getClosestPoints' distance).
double signed_body_distance(const FclBody& a, const FclBody& b);

/// The read-only descriptions every Bed Bathing env shares.
struct BedBathingAssets {
  static std::shared_ptr<const BedBathingAssets> load(const BedBathingConfig& config = {});

  BedBathingConfig config;
  RobotRig robot;  // tool link "wiper"
  HumanRigs humans;
  std::shared_ptr<const BedFurniture> furniture;
  std::shared_ptr<const FclShapes> wiper_fcl, cloth_fcl;
};

class BedBathingTask final : public Task {
 public:
  explicit BedBathingTask(std::shared_ptr<const BedBathingAssets> assets);
  ~BedBathingTask() override;

  const std::string& name() const override;
  int observation_size() const override { return BedBathingObservation::kSize; }
  int action_size() const override { return 7; }
  void reset(std::uint64_t seed, Eigen::VectorXd& observation) override;
  double step(const Eigen::VectorXd& action, Eigen::VectorXd& observation, StepInfo& info) override;
  /// The world with its entities named, the bathing targets as markers "target" and "cleaned"
  /// (valid after reset()).
  SceneView scene_view() const override;

  /// Cleans the episode's uncleaned targets within config.wipe_radius of `contacts` (world) and
  /// returns how many; step() calls it with the cloth's contacts with the person. Tests construct
  /// contacts with it (valid after reset()).
  int wipe(const std::vector<Eigen::Vector3d>& contacts);

  /// Read access for tests and the scripted controller (valid after reset()).
  const BedBathingAssets& assets() const { return *assets_; }
  Eigen::Vector3d landmark(human_model::Landmark landmark) const;           // world
  const std::vector<Eigen::Vector3d>& targets() const { return targets_; }  // world
  const std::vector<bool>& cleaned() const { return cleaned_; }
  int cleaned_count() const { return cleaned_count_; }
  Eigen::Isometry3d tool_pose() const;   // wiper tool frame, world
  Eigen::Isometry3d cloth_pose() const;  // world
  const BasePlacementResult& base_placement() const { return base_; }
  const human_model::Impairment& impairment() const { return impairment_; }
  int sex() const { return sex_; }
  MultiBodyInstance& robot();

 private:
  struct Scene;
  enum Entity { kRobot = 0, kTool, kHuman, kFurniture, kGround };
  void observe(Eigen::VectorXd& observation);
  void place_targets();  // the bathing targets on the person's current link poses

  std::shared_ptr<const BedBathingAssets> assets_;
  BulletShapes robot_shapes_;
  BedFurnitureShapes furniture_shapes_;
  std::unique_ptr<BulletShapes> human_com_shapes_[2];  // for settling
  std::unique_ptr<HumanColliders> human_colliders_[2];
  FclBody wiper_fcl_, cloth_fcl_;
  jaco_model::Data kinematics_data_;
  std::unique_ptr<Scene> scene_;

  // Episode state.
  int sex_ = 0;
  human_model::Impairment impairment_;
  BasePlacementResult base_;
  SettledHuman settled_;  // link_poses: the person's current pose (the arm moves under a tremor)
  human_model::Configuration pose_;  // the settled pose, its right arm moved by the tremor
  TremorMotion tremor_;
  long iteration_ = 0;                    // control steps since reset (the tremor's clock)
  std::vector<Eigen::Vector3d> targets_;  // world; they move with the arm
  std::vector<bool> cleaned_;
  int cleaned_count_ = 0;
  double tool_total_force_ = 0.0;
  // Scratch buffers, reused every step.
  Eigen::VectorXd arm_target_;
  std::vector<Eigen::Isometry3d> tool_poses_;
  std::vector<Eigen::Vector3d> contacts_;
  std::vector<ManifoldContact> manifold_contacts_;
};

}  // namespace assistive_sim
