#pragma once
// The Kinova Jaco 2 (j2s7s300) as Assistive Gym uses it (shared/reference/assistive_gym.md §4):
// the model with its tool mount frames, and the per-task mounting data.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "jaco_model/asset_paths.hpp"
#include "jaco_model/model.hpp"

namespace jaco_model::jaco {

inline constexpr int kArmDof = 7;                                         // q.head<7>() is the arm
inline constexpr const char* kEndEffectorLink = "j2s7s300_end_effector";  // PyBullet link 8

enum class Tool { kSpoon, kCup, kWiper, kScooper };
inline constexpr std::array<Tool, 4> kTools = {Tool::kSpoon, Tool::kCup, Tool::kWiper,
                                               Tool::kScooper};

/// Where a tool's base frame sits in the end-effector frame and how far the gripper opens (§4.3).
struct ToolMount {
  std::string frame_name;      // frame added by load_jaco_model(), e.g. "spoon_mount"
  Eigen::Vector3d position;    // m, in the end-effector frame
  Eigen::Vector3d rpy;         // rad, PyBullet Euler (R = Rz(yaw) Ry(pitch) Rx(roll))
  double gripper_opening = 0;  // rad, for finger joints 1-3
  Eigen::Isometry3d placement() const;
};
const ToolMount& tool_mount(Tool tool);

enum class Task { kFeeding, kDrinking, kBedBathing, kArmManipulation };

/// How a task mounts the robot and where its reset pose puts the end effector (§2, §4.2). World
/// positions are nominal: the tasks add U(+-0.05) to the target and, for bed tasks, a random base
/// offset and yaw found by the base-pose search.
struct TaskPlacement {
  Eigen::Vector3d base_offset;  // §4.2 toc_base_pos_offset
  Eigen::Vector3d base_anchor;  // what the offset is added to (wheelchair or bed reference)
  double base_yaw = 0.0;        // rad, nominal
  Eigen::Vector3d ee_target;    // world position of the reset pose of link 8
  Eigen::Vector3d ee_rpy;       // rad, §4.2 toc_ee_orient_rpy (PyBullet Euler)
  Tool tool = Tool::kSpoon;
  Eigen::Isometry3d base_pose() const;  // base_anchor + base_offset, rotated by base_yaw
};
const TaskPlacement& task_placement(Task task);

/// PyBullet's Euler convention: R = Rz(rpy.z) Ry(rpy.y) Rx(rpy.x).
Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy);

/// Loads the j2s7s300 URDF and adds one frame per tool mount on the end-effector link.
Model load_jaco_model(const std::string& urdf_path = default_urdf_path());

}  // namespace jaco_model::jaco
