#pragma once
// Assistive Gym's FeedingJaco-v1 (assistive_gym.md §2.1): the Jaco on the wheelchair carries a
// spoon with 8 food spheres to the mouth of a seated, static person.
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
struct FeedingConfig {
  RobotGains gains{0.025, 1.0,         // feeding.py motor_gains, motor_forces
                   0.05, 5};           // env.py take_step: action multiplier, frame skip
  int solver_iterations = 50;          // PyBullet default, kept by Feeding
  double finger_opening = 1.33;        // rad, jaco.py / §4.3 spoon gripper opening
  int food_per_axis = 2;               // 2 x 2 x 2 = 8 spheres
  double food_radius = 0.005;          // m
  double food_mass = 0.001;            // kg
  double food_rolling_friction = 0.0;  // rolling and spinning, as Assistive Gym
  int food_settle_steps = 25;          // stepSimulation calls before the first observation
  double mouth_radius = 0.03;          // m, food centre within this of the mouth is eaten
  double spill_distance = 0.1;         // m, food farther than this from the spoon spilled
  double food_in_mouth_reward = 20.0;
  double food_spilled_reward = -5.0;
  double bowl_jitter = 0.05;               // m, U(+-) in x and y
  double ik_target_jitter = 0.05;          // m, U(+-) in x, y and z
  int ik_max_attempts = 100;               // random restarts of the start-pose IK
  double ik_position_tolerance = 0.01;     // m, ik_random_restarts success threshold
  double ik_orientation_tolerance = 0.02;  // rad
  // config.ini [feeding]
  double distance_weight = 1.0;
  double action_weight = 0.01;
  double food_reward_weight = 1.0;
  double task_success_threshold = 0.75;
  HumanPreferenceWeights preferences;  // config.ini [human_preferences]
  /// human_impairment 'random' (§3.4); the tremor drives the head joints 20-23 with the arm's kp.
  std::vector<human_model::ImpairmentKind> impairments = all_impairments();

  int food_count() const { return food_per_axis * food_per_axis * food_per_axis; }
  int success_count() const;  // ceil(threshold * food_count()), 6 of 8
};

/// The read-only descriptions every Feeding env shares: robot with the welded spoon, both human
/// bodies, props and FCL shapes. Built once (parsing the URDFs) by load().
struct FeedingAssets {
  static std::shared_ptr<const FeedingAssets> load(const FeedingConfig& config = {});

  FeedingConfig config;
  RobotRig robot;  // tool link "spoon"
  HumanRigs humans;
  BodyDescription wheelchair, table, bowl, ground, spoon_only, food;
  std::shared_ptr<const FclShapes> wheelchair_fcl, table_fcl, spoon_fcl;
};

class FeedingTask final : public Task {
 public:
  explicit FeedingTask(std::shared_ptr<const FeedingAssets> assets);
  ~FeedingTask() override;

  const std::string& name() const override;
  int observation_size() const override { return 25; }
  int action_size() const override { return 7; }
  void reset(std::uint64_t seed, Eigen::VectorXd& observation) override;
  double step(const Eigen::VectorXd& action, Eigen::VectorXd& observation, StepInfo& info) override;
  /// The world with its entities named, the mouth marker (valid after reset()).
  SceneView scene_view() const override;

  /// Read access for tests and the scripted controller (valid after reset()).
  const FeedingAssets& assets() const { return *assets_; }
  Eigen::Vector3d mouth_position() const { return person_.mouth(); }
  const Eigen::Isometry3d& head_pose() const { return person_.head(); }  // world, human link 23
  const human_model::Impairment& impairment() const { return person_.impairment().impairment; }
  Eigen::Isometry3d spoon_pose() const;
  std::vector<Eigen::Vector3d> food_positions() const;
  bool start_pose_collision_free() const { return start_pose_collision_free_; }
  MultiBodyInstance& robot();
  /// Moves food particle `i` (testing the predicates on constructed states).
  void place_food(int i, const Eigen::Vector3d& position);

 private:
  struct Scene;
  enum Entity { kRobot = 0, kTool, kHuman, kFurniture, kBowl, kFood, kGround, kSpoonProxy };
  void simulate_step();
  void build_scene(std::mt19937_64& rng);
  void observe(Eigen::VectorXd& observation);

  std::shared_ptr<const FeedingAssets> assets_;
  // Per-env shapes, built once and reused by every episode.
  BulletShapes robot_shapes_, wheelchair_shapes_, table_shapes_, ground_shapes_, bowl_shapes_,
      food_shapes_, spoon_proxy_shapes_;
  SeatedPerson person_;  // both sexes' colliders; the episode's person
  RobotCollider robot_collider_;
  FclBody wheelchair_fcl_, table_fcl_, spoon_fcl_;
  jaco_model::Data kinematics_data_;
  std::unique_ptr<Scene> scene_;  // rebuilt by every reset, so episodes never share solver state

  // Episode state, written by reset() and step().
  bool start_pose_collision_free_ = false;
  double spoon_force_ = 0.0;
  // Scratch buffers, reused every step.
  Eigen::VectorXd arm_target_;
  StartPoseResult start_pose_;
  std::vector<Eigen::Isometry3d> spoon_poses_;
};

}  // namespace assistive_sim
