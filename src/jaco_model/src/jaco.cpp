#include "jaco_model/jaco.hpp"

#include <cmath>
#include <stdexcept>

#include "jaco_model/urdf_loader.hpp"

namespace jaco_model::jaco {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation;
  out.translation() = position;
  return out;
}

}  // namespace

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d ToolMount::placement() const {
  return pose(position, rpy_matrix(rpy));
}

const ToolMount& tool_mount(Tool tool) {
  // Assistive Gym jaco.py / task files (reference §4.3): offsets in link 8, gripper openings.
  static const ToolMount kSpoon{"spoon_mount", {0.10, -0.0225, 0.03}, {-0.1, -M_PI / 2, 0.0}, 1.33};
  static const ToolMount kCup{"cup_mount", {0.05, -0.005, 0.0}, {0.0, -M_PI / 2, M_PI / 2}, 0.63};
  static const ToolMount kWiper{"wiper_mount", {-0.01, 0.0, 0.03}, {0.0, -M_PI / 2, 0.0}, 1.10};
  static const ToolMount kScooper{
      "scooper_mount", {0.075, 0.0, 0.14}, {M_PI / 2, -M_PI / 2, 0.0}, 1.05};
  switch (tool) {
    case Tool::kSpoon:
      return kSpoon;
    case Tool::kCup:
      return kCup;
    case Tool::kWiper:
      return kWiper;
    case Tool::kScooper:
      return kScooper;
  }
  throw std::invalid_argument("tool_mount: unknown tool");
}

Eigen::Isometry3d TaskPlacement::base_pose() const {
  return pose(base_anchor + base_offset, rpy_matrix({0.0, 0.0, base_yaw}));
}

const TaskPlacement& task_placement(Task task) {
  // Reference §2.1-2.4 and §4.2. Wheelchair at (0, 0, 0.06); bed tasks offset from (-0.85, -0.4,
  // 0).
  static const Eigen::Vector3d kWheelchair(0.0, 0.0, 0.06);
  static const Eigen::Vector3d kBedReference(-0.85, -0.4, 0.0);
  static const TaskPlacement kFeeding{
      {-0.35, -0.3, 0.3},        kWheelchair, -M_PI / 2, {-0.15, -0.65, 1.15},
      {M_PI / 2, 0.0, M_PI / 2}, Tool::kSpoon};
  static const TaskPlacement kDrinking{{-0.35, -0.3, 0.3}, kWheelchair,          -M_PI / 2,
                                       {-0.2, -0.5, 1.1},  {0.0, M_PI / 2, 0.0}, Tool::kCup};
  static const TaskPlacement kBedBathing{{-0.05, 1.05, 0.6}, kBedReference,        0.0,
                                         {-0.6, 0.2, 1.0},   {0.0, M_PI / 2, 0.0}, Tool::kWiper};
  static const TaskPlacement kArmManipulation{
      {-0.25, 1.15, 0.6}, kBedReference,        0.0,
      {-1.0, 0.4, 0.8},   {0.0, M_PI / 2, 0.0}, Tool::kScooper};
  switch (task) {
    case Task::kFeeding:
      return kFeeding;
    case Task::kDrinking:
      return kDrinking;
    case Task::kBedBathing:
      return kBedBathing;
    case Task::kArmManipulation:
      return kArmManipulation;
  }
  throw std::invalid_argument("task_placement: unknown task");
}

Model load_jaco_model(const std::string& urdf_path) {
  Model model = load_model(urdf_path);
  if (model.nq < kArmDof)
    throw std::invalid_argument("urdf " + urdf_path + ": expected at least " +
                                std::to_string(kArmDof) + " movable joints for the Jaco arm, got " +
                                std::to_string(model.nq));
  const int end_effector = model.link_id(kEndEffectorLink);
  for (Tool tool : kTools) {
    const ToolMount& mount = tool_mount(tool);
    model.add_frame(mount.frame_name, end_effector, mount.placement());
  }
  return model;
}

}  // namespace jaco_model::jaco
