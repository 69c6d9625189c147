#pragma once
// Assistive Gym's FeedingJaco-v1 (assistive_gym.md §2.1): the Jaco on the wheelchair carries a
// spoon with 8 food spheres to the mouth of a seated, static person.
#include <human_model/body.hpp>
#include <human_model/joint_limits.hpp>
#include <jaco_model/data.hpp>
#include <jaco_model/model.hpp>
#include <memory>
#include <random>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/collision_queries.hpp"
#include "assistive_sim/multibody_instance.hpp"
#include "assistive_sim/static_body.hpp"
#include "assistive_sim/task.hpp"

namespace assistive_sim {

/// Every constant of the task, with its source.
struct FeedingConfig {
  double robot_kp = 0.025;          // feeding.py motor_gains
  double robot_max_force = 1.0;     // feeding.py motor_forces
  double action_multiplier = 0.05;  // env.py take_step
  int frame_skip = 5;               // env.py: 5 x 0.02 s per step
  int solver_iterations = 50;       // PyBullet default, kept by Feeding
  double finger_opening = 1.33;     // rad, jaco.py / §4.3 spoon gripper opening
  double finger_kp = 0.05;          // fingers: POSITION_CONTROL kp 0.05, force 500
  double finger_max_force = 500.0;
  int food_per_axis = 2;               // 2 x 2 x 2 = 8 spheres
  double food_radius = 0.005;          // m
  double food_mass = 0.001;            // kg
  double food_rolling_friction = 0.1;  // rolling and spinning; 0 in Assistive Gym (README)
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
  // config.ini [human_preferences]
  double velocity_weight = 0.25;
  double force_nontarget_weight = 0.01;
  double high_forces_weight = 0.05;
  double food_hit_weight = 1.0;
  double food_velocities_weight = 1.0;
  double high_force_threshold = 10.0;  // N, env.py human_preferences

  int food_count() const { return food_per_axis * food_per_axis * food_per_axis; }
  int success_count() const;  // ceil(threshold * food_count()), 6 of 8
};

/// The read-only descriptions every Feeding env shares: robot with the welded spoon, both human
/// bodies, props, FCL shapes and the IK model. Built once (parsing the URDFs) by load().
struct FeedingAssets {
  static std::shared_ptr<const FeedingAssets> load(const FeedingConfig& config = {});

  FeedingConfig config;
  BodyDescription robot;           // jaco URDF + "spoon" link on the end effector
  std::vector<int> arm_joints;     // (7) robot joint indices of joints 1..7
  std::vector<int> finger_joints;  // (3)
  int end_effector_link = -1;      // PyBullet link 8
  int spoon_link = -1;
  jaco_model::Model kinematics;                // for IK, q order below
  std::vector<int> kinematics_to_robot_joint;  // (nq) robot joint index of each jaco q entry
  int ik_frame = -1;                           // end-effector frame in `kinematics`
  int spoon_frame = -1;                        // spoon mount frame in `kinematics`
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();  // world
  Eigen::Isometry3d ik_target = Eigen::Isometry3d::Identity();   // nominal EE target, world
  Eigen::VectorXd nominal_arm_q;  // (7) IK solution at the nominal target (first IK seed)

  struct Human {
    human_model::Body body;
    human_model::JointLimits limits;
    BodyDescription description;
    std::vector<int> joint_of;  // (kNumJoints) description joint index of human_model joint i
    std::vector<int> link_of;   // (kNumJoints) description link index of human_model link i
    std::shared_ptr<const FclShapes> fcl;
  };
  Human humans[2];  // male, female

  BodyDescription wheelchair, table, bowl, ground, spoon_only, food;
  std::shared_ptr<const FclShapes> robot_fcl, wheelchair_fcl, table_fcl, spoon_fcl;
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

  /// Read access for tests and the scripted controller (valid after reset()).
  const FeedingAssets& assets() const { return *assets_; }
  Eigen::Vector3d mouth_position() const { return mouth_; }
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
  bool robot_collision_free(const Eigen::VectorXd& robot_q);
  void observe(Eigen::VectorXd& observation);

  std::shared_ptr<const FeedingAssets> assets_;
  // Per-env shapes, built once and reused by every episode.
  BulletShapes robot_shapes_, wheelchair_shapes_, table_shapes_, ground_shapes_, bowl_shapes_,
      food_shapes_, spoon_proxy_shapes_;
  std::unique_ptr<BulletShapes> human_shapes_[2];
  FclBody robot_fcl_, wheelchair_fcl_, table_fcl_, spoon_fcl_;
  std::unique_ptr<FclBody> human_fcl_[2];
  jaco_model::Data kinematics_data_;
  std::unique_ptr<Scene> scene_;  // rebuilt by every reset, so episodes never share solver state

  // Episode state, written by reset() and step().
  int sex_ = 0;                                 // index into assets_->humans
  std::vector<Eigen::Isometry3d> human_poses_;  // (human links) world
  Eigen::Vector3d mouth_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d head_ = Eigen::Isometry3d::Identity();
  std::vector<bool> food_in_world_, food_tracked_, food_active_;  // (food) see step()
  int food_in_mouth_ = 0, food_spilled_ = 0;
  bool start_pose_collision_free_ = false;
  double spoon_force_ = 0.0;
  // Scratch buffers, reused every step.
  Eigen::VectorXd arm_q_, arm_target_, robot_q_;
  std::vector<Eigen::Isometry3d> robot_poses_, spoon_poses_;
  std::vector<Eigen::Vector3d> food_centres_;
  ParticleResult particles_;
};

}  // namespace assistive_sim
