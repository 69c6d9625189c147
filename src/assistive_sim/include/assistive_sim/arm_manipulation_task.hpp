#pragma once
// Assistive Gym's ArmManipulationJaco-v1 (assistive_gym.md §2.4): a person lies on the bed with a
// limp right arm that fell onto the mattress; the Jaco, placed by the base-pose search, carries a
// scooper and must lift or push the arm onto the body (elbow to the stomach, wrist to the waist).
// Clean 7-DoF layout: 31-d observation, 7-d action (the original's 'both' arms give 45 / 14).
#include <human_model/impairment.hpp>
#include <memory>
#include <random>

#include "assistive_sim/base_placement.hpp"
#include "assistive_sim/bed_scene.hpp"
#include "assistive_sim/bed_task_episode.hpp"
#include "assistive_sim/human_preferences.hpp"
#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/robot_rig.hpp"
#include "assistive_sim/task.hpp"

namespace assistive_sim {

namespace props {
/// The scooper, measured from arm_manipulation_scooper_vhacd.obj: in the tool frame (x away from
/// the gripper, y up at the start pose) a scoop 8 cm wide rising from its tip (x 0.05) to a 10 cm
/// back wall (x -0.086 to -0.106), and the handle block (x -0.14 to -0.106, y 0.05 to 0.10)
/// whose back face is on the end-effector origin, tool (-0.14, 0.075, 0). 1 kg
/// (arm_manipulation.py), weightless, centre of mass at the tool origin as PyBullet's.
LinkDescription scooper();
/// The middle of the scooper's bowl (tool frame): where a scooped arm rests.
Eigen::Vector3d scooper_bowl_centre();
}  // namespace props

/// Every constant of the task, with its source.
struct ArmManipulationConfig {
  RobotGains gains{0.05, 20.0};  // jaco.py default kp, arm_manipulation.py motor_forces 20
  double finger_opening = 1.05;  // rad, §4.3 scooper
  // Scene (arm_manipulation.py)
  double settle_bed_friction = 5.0;  // during the 100 settling steps
  double bed_friction = 0.3;         // afterwards
  double settle_gravity = -1.0;      // m/s^2, world gravity while settling and while the arm falls
  int settle_steps = 100;            // the body settles, motors off
  int arm_fall_steps = 100;          // then the raised arm falls under weak motors
  double gravity = -9.81;            // on the arm afterwards (robot and tool weightless)
  double arm_motor_kp = 0.05;        // setup_joints reactive_gain
  double arm_motor_force = 0.01;     // reactive_force, times the strength (weakness impairment)
  Eigen::Vector3d nightstand_anchor{-1.2, 0.7, 0.0};
  // Start pose and base search (§2.4)
  Eigen::Vector3d start_position{-1.0, 0.4, 0.8};
  double start_jitter = 0.05;  // m, U(+-) per axis
  int base_candidates = 50;
  // Impairment 'no_tremor': none, limits or weakness
  std::vector<human_model::ImpairmentKind> impairments = {human_model::ImpairmentKind::kNone,
                                                          human_model::ImpairmentKind::kLimits,
                                                          human_model::ImpairmentKind::kWeakness};
  // config.ini [arm_manipulation]
  double distance_human_weight = 0.5;
  double distance_end_effector_weight = 0.25;  // applied twice in the original (both arms)
  double action_weight = 0.01;
  double task_success_threshold = -0.7;  // m, on the episode's best arm score
  HumanPreferenceWeights preferences;    // config.ini [human_preferences]
  double pressure_distance = 0.01;       // m, tool-human closest points counted for the pressure
};

/// Observation layout (indices into the 31-d vector, robot base frame).
struct ArmManipulationObservation {
  static constexpr int kToolPose = 0;    // tool position (3) and quaternion x, y, z, w (4)
  static constexpr int kJoints = 7;      // Jaco joints 1..7, wrapped to [-pi, pi)
  static constexpr int kLandmarks = 14;  // right shoulder, elbow, wrist, stomach, waist (3 each)
  static constexpr int kElbow = kLandmarks + 3;   // of them, the elbow
  static constexpr int kWrist = kLandmarks + 6;   // the wrist
  static constexpr int kWaist = kLandmarks + 12;  // the waist
  static constexpr int kToolForce = 29;           // tool contact normal force with anything, N
  static constexpr int kForceOnHuman = 30;        // robot and tool normal force on the person, N
  static constexpr int kSize = 31;
};

/// The read-only descriptions every Arm Manipulation env shares.
struct ArmManipulationAssets {
  static std::shared_ptr<const ArmManipulationAssets> load(
      const ArmManipulationConfig& config = {});

  ArmManipulationConfig config;
  RobotRig robot;
  HumanRigs humans;
  std::shared_ptr<const BedFurniture> furniture;
  struct Person {
    BodyDescription arm;                // the chest (no collision) and the right-arm links 0-9
    BodyDescription without_arm;        // the whole body with the right arm's collisions removed
    std::vector<int> arm_link_in_body;  // (arm links) description link of each arm link
    std::vector<int> arm_joints;        // (10) arm joint of human_model joints 0-9
  };
  Person persons[2];  // male, female, as humans.rigs
};

class ArmManipulationTask final : public Task {
 public:
  explicit ArmManipulationTask(std::shared_ptr<const ArmManipulationAssets> assets);
  ~ArmManipulationTask() override;

  const std::string& name() const override;
  int observation_size() const override { return ArmManipulationObservation::kSize; }
  int action_size() const override { return 7; }
  void reset(std::uint64_t seed, Eigen::VectorXd& observation) override;
  double step(const Eigen::VectorXd& action, Eigen::VectorXd& observation, StepInfo& info) override;
  SceneView scene_view() const override;

  /// arm_manipulation.py's score: -|elbow - stomach| - |wrist - waist| (m, <= 0).
  static double arm_score(const Eigen::Vector3d& elbow, const Eigen::Vector3d& stomach,
                          const Eigen::Vector3d& wrist, const Eigen::Vector3d& waist);

  /// Read access for tests and the scripted controller (valid after reset()).
  const ArmManipulationAssets& assets() const { return *assets_; }
  Eigen::Vector3d landmark(human_model::Landmark landmark) const;  // world, current
  Eigen::Isometry3d tool_pose() const;                             // world
  const Eigen::Isometry3d& robot_base() const { return base_.base; }
  const BasePlacementResult& base_placement() const { return base_; }
  const human_model::Impairment& impairment() const { return impairment_; }
  double best_score() const { return best_score_; }
  MultiBodyInstance& robot();
  MultiBodyInstance& human_arm();
  int sex() const { return sex_; }

 private:
  struct Scene;
  enum Entity { kRobot = 0, kTool, kHuman, kFurniture, kGround };
  void update_human_poses();
  void observe(Eigen::VectorXd& observation);
  double tool_force_with(int entity) const;

  std::shared_ptr<const ArmManipulationAssets> assets_;
  BulletShapes robot_shapes_;
  BedFurnitureShapes furniture_shapes_;
  std::unique_ptr<BulletShapes> body_com_shapes_[2], arm_shapes_[2], without_arm_shapes_[2];
  jaco_model::Data kinematics_data_;
  std::unique_ptr<Scene> scene_;

  // Episode state.
  int sex_ = 0;
  human_model::Impairment impairment_;
  BodyDescription arm_body_;  // the person's arm with this episode's (scaled) joint limits
  BasePlacementResult base_;
  std::vector<Eigen::Isometry3d> human_poses_;  // (description links) world, arm links live
  double best_score_ = 0.0;
  double tool_total_force_ = 0.0, force_on_human_ = 0.0;
  Eigen::VectorXd arm_target_;
};

}  // namespace assistive_sim
