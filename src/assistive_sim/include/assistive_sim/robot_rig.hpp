#pragma once
// The Jaco of every task: the URDF with the task's tool welded to the end effector
// (assistive_gym.md §4.3), its joint maps, the jaco_model IK model, the start-pose IK with
// collision rejection, and PyBullet-style action application (§1.2).
#include <functional>
#include <jaco_model/data.hpp>
#include <jaco_model/jaco.hpp>
#include <jaco_model/model.hpp>
#include <memory>
#include <string>
#include <vector>

#include "assistive_sim/bullet_shapes.hpp"
#include "assistive_sim/fcl_body.hpp"
#include "assistive_sim/multibody_instance.hpp"

namespace assistive_sim {

/// What a task chooses about its robot.
struct RobotRigOptions {
  jaco_model::jaco::Tool tool = jaco_model::jaco::Tool::kSpoon;  // mount offset (§4.3)
  LinkDescription tool_link;                                     // its geometry, in the tool frame
  std::string tool_name = "tool";                                // link name in the description
  jaco_model::jaco::Task placement = jaco_model::jaco::Task::kFeeding;  // base and EE target (§4.2)
  double finger_opening = 1.33;  // rad, joints 9/11/13 (§4.3)
};

/// The read-only description of the robot with its tool, shared by every env of a task.
struct RobotRig {
  /// Parses the Jaco URDF, welds the tool, and solves the nominal start pose (IK at the
  /// placement's EE target from the middle of the joint ranges, seed 1001). Throws
  /// std::runtime_error when that IK fails.
  static RobotRig load(const RobotRigOptions& options);

  BodyDescription body;            // jaco URDF + the tool link on the end effector
  std::vector<int> arm_joints;     // (7) body joint indices of joints 1..7
  std::vector<int> finger_joints;  // (3)
  int end_effector_link = -1;      // PyBullet link 8
  int tool_link = -1;
  double finger_opening = 0.0;                 // rad
  jaco_model::Model kinematics;                // for IK, q order below
  std::vector<int> kinematics_to_robot_joint;  // (nq) body joint index of each jaco q entry
  std::vector<int> arm_kinematics_index;       // (7) jaco q index of arm joint a
  int ik_frame = -1;                           // end-effector frame in `kinematics`
  int tool_frame = -1;                         // tool mount frame in `kinematics`
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();       // placement base pose, world
  Eigen::Isometry3d ik_target = Eigen::Isometry3d::Identity();  // placement EE target, world
  Eigen::VectorXd nominal_arm_q;  // (7) IK solution at the nominal target (first IK seed)
  std::shared_ptr<const FclShapes> fcl;

  /// A jaco q (nq) with the nominal arm pose and open fingers: the start-pose IK seed.
  Eigen::VectorXd nominal_kinematics_q() const;
  /// Writes the jaco q entries into the body joint vector `robot_q` (other entries untouched).
  void kinematics_to_robot(const Eigen::VectorXd& kinematics_q, Eigen::VectorXd& robot_q) const;
};

/// The start-pose IK of a reset (env.py ik_random_restarts): random restarts until the EE reaches
/// `target` within the tolerances and `accept` agrees.
struct StartPoseRequest {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();    // robot base, world
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // EE target, world
  double position_tolerance = 0.01;                          // m (ik_random_restarts)
  double orientation_tolerance = 0.02;                       // rad
  int max_attempts = 100;                                    // random restarts
  // true: every attempt starts at random joint angles, so the arm's redundancy (elbow, wrist
  // turns) varies between episodes as with ik_random_restarts' random rest poses; false: the
  // first attempt starts at the nominal pose (nearly the same arm configuration every episode).
  bool random_first_attempt = false;
  std::uint64_t seed = 0;
  /// Accepts a candidate (body joint vector, fingers not yet opened); null accepts all.
  std::function<bool(const Eigen::VectorXd& robot_q)> accept;
};

struct StartPoseResult {
  bool solved = false;      // false: the best (last) attempt is returned anyway
  Eigen::VectorXd robot_q;  // (body joints) the configuration, fingers at the opening
};

/// Solves a StartPoseRequest with the per-env `data` of rig.kinematics.
void solve_start_pose(const RobotRig& rig, jaco_model::Data& data, const StartPoseRequest& request,
                      StartPoseResult& result);

/// Per-env FCL copy of the robot for rejecting start poses; links rigidly attached to the root
/// (the mount) are disabled.
class RobotCollider {
 public:
  explicit RobotCollider(const RobotRig& rig);
  /// True when the robot at `robot_q` on `base` touches none of `others` (FCL).
  bool collision_free(const Eigen::Isometry3d& base, const Eigen::VectorXd& robot_q,
                      const std::vector<const FclBody*>& others);

 private:
  const RobotRig& rig_;
  FclBody fcl_;
  std::vector<Eigen::Isometry3d> poses_;
};

/// How a task's robot is put into a World and driven.
struct RobotGains {
  double arm_kp = 0.05;        // jaco.py motor_gains default (Feeding 0.025, Drinking 0.005)
  double arm_max_force = 1.0;  // jaco.py motor_forces default (ArmManipulation 20)
  double action_multiplier = 0.05;  // env.py take_step
  int frame_skip = 5;               // env.py: targets accumulate frame_skip deltas
};

struct RobotSpawnOptions {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  int entity = -1;       // ColliderTag entity of the arm links
  int tool_entity = -1;  // of the tool link
  int collision_group = 1;
  int collision_mask = -1;
};

/// Adds the robot to `world` at `robot_q` (every body joint, zero velocity), the fingers welded
/// at the opening and the arm held where it is, with `gains`. `shapes` are rig.body's, COM frame.
std::unique_ptr<MultiBodyInstance> spawn_robot(World& world, const RobotRig& rig,
                                               const BulletShapes& shapes,
                                               const Eigen::VectorXd& robot_q,
                                               const RobotSpawnOptions& options,
                                               const RobotGains& gains);

/// env.py take_step for the arm: target = measured q + frame_skip x multiplier x clip(a, -1, 1),
/// a joint's delta dropping to 0 once it would leave its limits; then sets the motors. `target`
/// is scratch (7), left holding the targets.
void apply_arm_action(const RobotRig& rig, MultiBodyInstance& robot, const Eigen::VectorXd& action,
                      const RobotGains& gains, Eigen::VectorXd& target);

}  // namespace assistive_sim
