#pragma once
// Assistive Gym's DrinkingJaco-v1 (assistive_gym.md §2.2): the Jaco on the wheelchair carries a
// cup of 64 water spheres to the mouth of a seated, static person and tilts it to pour.
#include <jaco_model/data.hpp>
#include <memory>
#include <random>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/human_preferences.hpp"
#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/particle_set.hpp"
#include "assistive_sim/robot_rig.hpp"
#include "assistive_sim/seated_person.hpp"
#include "assistive_sim/static_body.hpp"
#include "assistive_sim/task.hpp"

namespace assistive_sim {

/// Every constant of the task, with its source.
struct DrinkingConfig {
  RobotGains gains{0.005, 1.0,          // drinking.py motor_gains, motor_forces (jaco default)
                   0.05, 5};            // env.py take_step: action multiplier, frame skip
  int sub_steps = 4;                    // drinking.py setPhysicsEngineParameter numSubSteps
  int solver_iterations = 10;           // drinking.py numSolverIterations
  double finger_opening = 0.63;         // rad, §4.3 cup gripper opening
  int water_per_axis = 4;               // 4 x 4 x 4 = 64 spheres
  double water_radius = 0.005;          // m
  double water_mass = 0.001;            // kg
  double water_rolling_friction = 0.0;  // rolling and spinning, as Assistive Gym
  int water_settle_steps = 50;  // stepSimulation calls (4 sub-steps each) before the first obs
  double mouth_radius = 0.03;   // m, "hard": a particle centre within this of the mouth drinks
  double spill_distance = 0.1;  // m, farther than this from the cup: spilled
  double water_in_mouth_reward = 10.0;
  double water_spilled_reward = -1.0;
  double ik_target_jitter = 0.05;          // m, U(+-) in x, y and z
  int ik_max_attempts = 100;               // random restarts of the start-pose IK
  double ik_position_tolerance = 0.01;     // m, ik_random_restarts success threshold
  double ik_orientation_tolerance = 0.02;  // rad
  // config.ini [drinking]
  double distance_weight = 1.0;
  double action_weight = 0.01;
  double cup_tilt_weight = 0.1;
  double drinking_reward_weight = 1.0;
  double task_success_threshold = 0.75;
  HumanPreferenceWeights preferences;  // config.ini [human_preferences]
  /// human_impairment 'random' (§3.4); the tremor drives the head joints 20-23 with the arm's kp.
  std::vector<human_model::ImpairmentKind> impairments = all_impairments();

  int water_count() const { return water_per_axis * water_per_axis * water_per_axis; }
  int success_count() const;  // ceil(threshold * water_count()), 48 of 64
};

/// The read-only descriptions every Drinking env shares.
struct DrinkingAssets {
  static std::shared_ptr<const DrinkingAssets> load(const DrinkingConfig& config = {});

  DrinkingConfig config;
  RobotRig robot;  // tool link "cup"
  HumanRigs humans;
  BodyDescription wheelchair, ground, cup_only, water;
  std::shared_ptr<const FclShapes> wheelchair_fcl, cup_fcl;
};

class DrinkingTask final : public Task {
 public:
  explicit DrinkingTask(std::shared_ptr<const DrinkingAssets> assets);
  ~DrinkingTask() override;

  const std::string& name() const override;
  int observation_size() const override { return 25; }
  int action_size() const override { return 7; }
  void reset(std::uint64_t seed, Eigen::VectorXd& observation) override;
  double step(const Eigen::VectorXd& action, Eigen::VectorXd& observation, StepInfo& info) override;
  /// The world with its entities named, the mouth marker (valid after reset()).
  SceneView scene_view() const override;

  /// Read access for tests and the scripted controller (valid after reset()).
  const DrinkingAssets& assets() const { return *assets_; }
  Eigen::Vector3d mouth_position() const { return person_.mouth(); }
  const human_model::Impairment& impairment() const { return person_.impairment().impairment; }
  Eigen::Isometry3d cup_pose() const;  // the tool base frame, world
  Eigen::Vector3d cup_top_centre() const;
  Eigen::Vector3d cup_bottom_centre() const;
  /// The tilt term's angle: roll of the cup frame C (Euler x of PyBullet), rad.
  double cup_roll() const;
  std::vector<Eigen::Vector3d> water_positions() const;
  /// True when `point` is in the cup's predicate cylinder (r 0.05 m between the centres).
  bool in_cup(const Eigen::Vector3d& point) const;
  bool start_pose_collision_free() const { return start_pose_collision_free_; }
  MultiBodyInstance& robot();
  /// Moves water particle `i` (testing the predicates on constructed states).
  void place_water(int i, const Eigen::Vector3d& position);

 private:
  struct Scene;
  enum Entity { kRobot = 0, kTool, kHuman, kFurniture, kWater, kGround, kCupProxy };
  void simulate_step();
  void build_scene(std::mt19937_64& rng);
  void observe(Eigen::VectorXd& observation);

  std::shared_ptr<const DrinkingAssets> assets_;
  BulletShapes robot_shapes_, wheelchair_shapes_, ground_shapes_, water_shapes_, cup_proxy_shapes_;
  SeatedPerson person_;  // both sexes' colliders; the episode's person
  RobotCollider robot_collider_;
  FclBody wheelchair_fcl_, cup_fcl_;
  jaco_model::Data kinematics_data_;
  std::unique_ptr<Scene> scene_;

  bool start_pose_collision_free_ = false;
  double cup_force_ = 0.0;
  Eigen::VectorXd arm_target_;
  StartPoseResult start_pose_;
  std::vector<Eigen::Isometry3d> cup_poses_;
  std::vector<bool> held_;  // (water) in the cup this step
};

}  // namespace assistive_sim
