#include "assistive_sim/robot_rig.hpp"

#include <fstream>
#include <jaco_model/asset_paths.hpp>
#include <jaco_model/inverse_kinematics.hpp>
#include <jaco_model/mesh_io.hpp>
#include <sstream>
#include <stdexcept>

#include "assistive_sim/collision_queries.hpp"

namespace assistive_sim {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

/// True for links rigidly attached to the root (they sit in the mount and never move).
std::vector<bool> links_fixed_to_root(const BodyDescription& body) {
  std::vector<bool> fixed(body.links.size(), false);
  fixed[0] = true;
  for (std::size_t j = 0; j < body.joints.size(); ++j) {
    fixed[j + 1] = !body.joints[j].movable() && fixed[body.joints[j].parent_link];
  }
  return fixed;
}

}  // namespace

RobotRig RobotRig::load(const RobotRigOptions& options) {
  namespace jaco = jaco_model::jaco;
  RobotRig rig;
  const std::string urdf_path = jaco_model::default_urdf_path();
  const std::string urdf_directory = directory_of(urdf_path);
  MeshLoader load_mesh = [&urdf_directory](const std::string& uri, const Eigen::Vector3d& scale) {
    const jaco_model::Mesh mesh =
        jaco_model::load_mesh(jaco_model::resolve_mesh_uri(uri, urdf_directory), scale);
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(mesh.vertex_count()));
    for (int i = 0; i < mesh.vertex_count(); ++i) points[i] = mesh.vertices.col(i);
    return points;
  };
  rig.body = parse_urdf(read_file(urdf_path), load_mesh);
  const jaco::ToolMount& mount = jaco::tool_mount(options.tool);
  LinkDescription tool = options.tool_link;
  tool.name = options.tool_name;
  attach_fixed_link(rig.body, jaco::kEndEffectorLink, mount.placement(), std::move(tool),
                    options.tool_name + "_weld");
  for (int j = 1; j <= 7; ++j) {
    rig.arm_joints.push_back(rig.body.joint_index("j2s7s300_joint_" + std::to_string(j)));
  }
  for (int f = 1; f <= 3; ++f) {
    rig.finger_joints.push_back(rig.body.joint_index("j2s7s300_joint_finger_" + std::to_string(f)));
  }
  rig.end_effector_link = rig.body.link_index(jaco::kEndEffectorLink);
  rig.tool_link = rig.body.link_index(options.tool_name);
  rig.finger_opening = options.finger_opening;

  rig.kinematics = jaco::load_jaco_model(urdf_path);
  const jaco_model::Model& model = rig.kinematics;
  rig.arm_kinematics_index.assign(7, -1);
  for (int k = 0; k < model.nq; ++k) {
    const int joint = rig.body.joint_index(model.joints[model.q_joints[k]].name);
    rig.kinematics_to_robot_joint.push_back(joint);
    for (int a = 0; a < 7; ++a) {
      if (rig.arm_joints[a] == joint) rig.arm_kinematics_index[a] = k;
    }
  }
  rig.ik_frame = model.frame_id(jaco::kEndEffectorLink);
  rig.tool_frame = model.frame_id(mount.frame_name);
  const jaco::TaskPlacement& placement = jaco::task_placement(options.placement);
  rig.base = placement.base_pose();
  rig.ik_target.translation() = placement.ee_target;
  rig.ik_target.linear() = jaco::rpy_matrix(placement.ee_rpy);
  rig.fcl = std::make_shared<const FclShapes>(rig.body);

  // The nominal start pose: every reset starts its IK from it.
  jaco_model::Data data(model);
  jaco_model::IkRequest request;
  request.frame = rig.ik_frame;
  request.target = rig.base.inverse() * rig.ik_target;
  request.q_seed = 0.5 * (model.lower_limits + model.upper_limits);
  request.position_tolerance = 1e-4;
  request.orientation_tolerance = 1e-3;
  request.max_iterations = 200;
  request.max_attempts = 500;
  request.seed = 1001;  // Assistive Gym's default seed
  jaco_model::IkResult result;
  if (!jaco_model::solve_ik(model, data, request, result)) {
    throw std::runtime_error("RobotRig: no IK solution for the nominal start pose of '" +
                             options.tool_name + "'");
  }
  rig.nominal_arm_q = result.q.head(7);
  return rig;
}

Eigen::VectorXd RobotRig::nominal_kinematics_q() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kinematics.nq);
  for (int k = 0; k < kinematics.nq; ++k) {
    const int joint = kinematics_to_robot_joint[k];
    for (int a = 0; a < 7; ++a) {
      if (arm_joints[a] == joint) q[k] = nominal_arm_q[a];
    }
    for (int finger : finger_joints) {
      if (finger == joint) q[k] = finger_opening;
    }
  }
  return q;
}

void RobotRig::kinematics_to_robot(const Eigen::VectorXd& kinematics_q,
                                   Eigen::VectorXd& robot_q) const {
  for (int k = 0; k < static_cast<int>(kinematics_q.size()); ++k) {
    robot_q[kinematics_to_robot_joint[k]] = kinematics_q[k];
  }
}

void solve_start_pose(const RobotRig& rig, jaco_model::Data& data, const StartPoseRequest& request,
                      StartPoseResult& result) {
  if (result.robot_q.size() != static_cast<Eigen::Index>(rig.body.joints.size())) {
    result.robot_q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.body.joints.size()));
  }
  jaco_model::IkRequest ik_request;
  ik_request.frame = rig.ik_frame;
  ik_request.target = request.base.inverse() * request.target;
  ik_request.q_seed = rig.nominal_kinematics_q();
  ik_request.position_tolerance = request.position_tolerance;
  ik_request.orientation_tolerance = request.orientation_tolerance;
  ik_request.max_attempts = request.max_attempts;
  ik_request.first_attempt_from_seed = !request.random_first_attempt;
  ik_request.seed = request.seed;
  if (request.accept) {
    ik_request.accept = [&rig, &request, &result](const Eigen::VectorXd& q) {
      rig.kinematics_to_robot(q, result.robot_q);
      return request.accept(result.robot_q);
    };
  }
  jaco_model::IkResult ik;
  result.solved = jaco_model::solve_ik(rig.kinematics, data, ik_request, ik);
  rig.kinematics_to_robot(ik.q, result.robot_q);
  for (int finger : rig.finger_joints) result.robot_q[finger] = rig.finger_opening;
}

RobotCollider::RobotCollider(const RobotRig& rig) : rig_(rig), fcl_(rig.fcl) {
  const std::vector<bool> fixed = links_fixed_to_root(rig.body);
  for (std::size_t l = 0; l < fixed.size(); ++l) {
    if (fixed[l]) fcl_.set_link_enabled(static_cast<int>(l), false);
  }
}

bool RobotCollider::collision_free(const Eigen::Isometry3d& base, const Eigen::VectorXd& robot_q,
                                   const std::vector<const FclBody*>& others) {
  link_poses(rig_.body, base, robot_q, poses_);
  fcl_.set_link_poses(poses_);
  BodyCollisionRequest request;
  request.a = &fcl_;
  BodyCollisionResult result;
  for (const FclBody* other : others) {
    request.b = other;
    if (collide_bodies(request, result)) return false;
  }
  return true;
}

std::unique_ptr<MultiBodyInstance> spawn_robot(World& world, const RobotRig& rig,
                                               const BulletShapes& shapes,
                                               const Eigen::VectorXd& robot_q,
                                               const RobotSpawnOptions& options,
                                               const RobotGains& gains) {
  MultiBodyOptions multibody;
  multibody.base_pose = options.base;
  multibody.entity = options.entity;
  multibody.collision_group = options.collision_group;
  multibody.collision_mask = options.collision_mask;
  for (int finger : rig.finger_joints)
    multibody.welded_joints.emplace_back(finger, rig.finger_opening);
  auto robot = std::make_unique<MultiBodyInstance>(world, rig.body, shapes, multibody);
  robot->set_link_entity(rig.tool_link, options.tool_entity);
  std::vector<int> all_joints(rig.body.joints.size());
  for (std::size_t j = 0; j < all_joints.size(); ++j) all_joints[j] = static_cast<int>(j);
  robot->reset_joints(all_joints, robot_q);
  Eigen::VectorXd arm_q;
  robot->joint_positions(rig.arm_joints, arm_q);
  robot->set_position_targets(rig.arm_joints, arm_q, gains.arm_kp, gains.arm_max_force);
  return robot;
}

void apply_arm_action(const RobotRig& rig, MultiBodyInstance& robot, const Eigen::VectorXd& action,
                      const RobotGains& gains, Eigen::VectorXd& target) {
  robot.joint_positions(rig.arm_joints, target);
  for (int a = 0; a < 7; ++a) {
    const JointDescription& joint = rig.body.joints[rig.arm_joints[a]];
    double delta = gains.action_multiplier * std::clamp(action[a], -1.0, 1.0);
    for (int s = 0; s < gains.frame_skip; ++s) {
      const double next = target[a] + delta;
      if (joint.has_limits && (next < joint.lower || next > joint.upper)) {
        delta = 0;
        target[a] = std::clamp(target[a], joint.lower, joint.upper);
      } else {
        target[a] = next;
      }
    }
  }
  robot.set_position_targets(rig.arm_joints, target, gains.arm_kp, gains.arm_max_force);
}

}  // namespace assistive_sim
