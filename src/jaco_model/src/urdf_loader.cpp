#include "jaco_model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "jaco_model/asset_paths.hpp"

namespace jaco_model {
namespace {

// Collects urdfdom's console_bridge messages so a parse failure can say what was wrong.
class MessageCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& text, const std::string& source) {
  // console_bridge's handler is process-wide; loads are serialised while it is swapped.
  static std::mutex handler_mutex;
  std::lock_guard<std::mutex> lock(handler_mutex);
  MessageCollector collector;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr parsed;
  try {
    parsed = urdf::parseURDF(text);
  } catch (const std::exception& error) {
    console_bridge::useOutputHandler(previous);
    throw std::invalid_argument("urdf " + source + ": does not parse: " + error.what());
  }
  console_bridge::useOutputHandler(previous);
  if (!parsed)
    throw std::invalid_argument("urdf " + source + ": does not parse: " +
                                (collector.messages().empty()
                                     ? std::string("urdfdom gave no reason")
                                     : collector.messages()));
  return parsed;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  out.translation() << pose.position.x, pose.position.y, pose.position.z;
  return out;
}

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, const std::string& source,
               const std::string& base_directory)
      : urdf_(urdf), base_directory_(std::filesystem::absolute(base_directory).string()) {
    model_.name = urdf.getName();
    model_.source = source;
  }

  Model build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw std::invalid_argument("urdf " + model_.source + ": has no root link");
    add_link(*root, -1);
    model_.lower_limits.resize(model_.nq);
    model_.upper_limits.resize(model_.nq);
    for (int i = 0; i < model_.nq; ++i) {
      const Joint& joint = model_.joints[model_.q_joints[i]];
      model_.lower_limits[i] = joint.lower;
      model_.upper_limits[i] = joint.upper;
    }
    for (int l = 0; l < model_.link_count(); ++l)
      model_.frames.push_back({model_.links[l].name, l, Eigen::Isometry3d::Identity()});
    return std::move(model_);
  }

 private:
  // Depth first, so joint j's child is link j + 1 (PyBullet's numbering).
  void add_link(const urdf::Link& source, int parent_joint) {
    const int id = model_.link_count();
    Link link;
    link.name = source.name;
    link.parent_joint = parent_joint;
    if (parent_joint >= 0) {
      const Joint& joint = model_.joints[parent_joint];
      link.support = model_.links[joint.parent_link].support;
      if (joint.type != JointType::kFixed) link.support.push_back(parent_joint);
    }
    if (source.inertial) {
      const Eigen::Isometry3d origin = to_isometry(source.inertial->origin);
      const urdf::Inertial& in = *source.inertial;
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.inertial.mass = in.mass;
      link.inertial.center_of_mass = origin.translation();
      link.inertial.inertia = origin.linear() * inertia * origin.linear().transpose();
    }
    for (const urdf::VisualSharedPtr& visual : source.visual_array)
      if (visual && visual->geometry)
        link.visuals.push_back(geometry(*visual->geometry, visual->origin, source.name, "visual"));
    for (const urdf::CollisionSharedPtr& collision : source.collision_array)
      if (collision && collision->geometry)
        link.collisions.push_back(
            geometry(*collision->geometry, collision->origin, source.name, "collision"));
    model_.links.push_back(std::move(link));

    for (const urdf::JointSharedPtr& child : source.child_joints) {
      const int joint_id = add_joint(*child, id);
      model_.links[id].child_joints.push_back(joint_id);
      const urdf::LinkConstSharedPtr child_link = urdf_.getLink(child->child_link_name);
      add_link(*child_link, joint_id);
    }
  }

  int add_joint(const urdf::Joint& source, int parent_link) {
    const std::string where = "urdf " + model_.source + ": joint '" + source.name + "'";
    Joint joint;
    joint.name = source.name;
    joint.parent_link = parent_link;
    joint.child_link = model_.link_count();
    joint.origin = to_isometry(source.parent_to_joint_origin_transform);
    switch (source.type) {
      case urdf::Joint::FIXED:
        joint.type = JointType::kFixed;
        break;
      case urdf::Joint::REVOLUTE:
        joint.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        joint.type = JointType::kContinuous;
        break;
      default:
        throw std::invalid_argument(where +
                                    ": unsupported type (expected fixed, revolute or continuous)");
    }
    if (joint.type != JointType::kFixed) {
      const Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
      if (!(axis.norm() > 1e-9)) throw std::invalid_argument(where + ": axis has zero length");
      joint.axis = axis.normalized();
      joint.q_index = model_.nq++;
      model_.q_joints.push_back(static_cast<int>(model_.joints.size()));
      if (source.limits) {
        joint.lower = source.limits->lower;
        joint.upper = source.limits->upper;
        joint.velocity_limit = source.limits->velocity;
        joint.effort_limit = source.limits->effort;
      }
      if (joint.type == JointType::kContinuous && !(joint.lower < joint.upper)) {
        joint.lower = -2.0 * M_PI;
        joint.upper = 2.0 * M_PI;
      }
      if (!(joint.lower <= joint.upper))
        throw std::invalid_argument(where + ": limit lower " + std::to_string(joint.lower) +
                                    " is above upper " + std::to_string(joint.upper));
    }
    model_.joints.push_back(joint);
    return static_cast<int>(model_.joints.size()) - 1;
  }

  Geometry geometry(const urdf::Geometry& source, const urdf::Pose& origin,
                    const std::string& link_name, const char* role) const {
    Geometry out;
    out.origin = to_isometry(origin);
    switch (source.type) {
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(source);
        out.shape = Geometry::Shape::kMesh;
        out.mesh_path = resolve_mesh_uri(mesh.filename, base_directory_);
        out.mesh_scale << mesh.scale.x, mesh.scale.y, mesh.scale.z;
        if (!std::filesystem::is_regular_file(out.mesh_path))
          throw std::invalid_argument("urdf " + model_.source + ": link '" + link_name + "' " +
                                      role + " mesh '" + mesh.filename + "' not found (looked at " +
                                      out.mesh_path + ")");
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(source);
        out.shape = Geometry::Shape::kBox;
        out.box_size << box.dim.x, box.dim.y, box.dim.z;
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(source);
        out.shape = Geometry::Shape::kCylinder;
        out.radius = cylinder.radius;
        out.length = cylinder.length;
        break;
      }
      case urdf::Geometry::SPHERE:
        out.shape = Geometry::Shape::kSphere;
        out.radius = static_cast<const urdf::Sphere&>(source).radius;
        break;
    }
    return out;
  }

  const urdf::ModelInterface& urdf_;
  std::string base_directory_;
  Model model_;
};

}  // namespace

Model load_model_from_string(const std::string& urdf_text, const std::string& source_name,
                             const std::string& base_directory) {
  const urdf::ModelInterfaceSharedPtr parsed = parse_urdf_text(urdf_text, source_name);
  return ModelBuilder(*parsed, source_name, base_directory).build();
}

Model load_model(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw std::invalid_argument("urdf " + urdf_path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string directory =
      std::filesystem::absolute(urdf_path).parent_path().lexically_normal().string();
  return load_model_from_string(text.str(), urdf_path, directory);
}

}  // namespace jaco_model
