#include "assistive_sim/body_description.hpp"

#include <LinearMath/btConvexHullComputer.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace assistive_sim {
namespace {

constexpr const char* kCapsulePrefix = "capsule:";
constexpr const char* kCapsuleCapPrefix = "capsule_cap:";

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

Shape shape_from_urdf(const urdf::Collision& collision, const std::string& link_name,
                      const MeshLoader& load_mesh) {
  const Eigen::Isometry3d origin = to_isometry(collision.origin);
  const std::string where = "URDF link '" + link_name + "' collision";
  if (!collision.geometry) throw std::invalid_argument(where + ": missing <geometry>");
  switch (collision.geometry->type) {
    case urdf::Geometry::SPHERE:
      return Shape::sphere(static_cast<const urdf::Sphere&>(*collision.geometry).radius, origin);
    case urdf::Geometry::BOX: {
      const auto& dim = static_cast<const urdf::Box&>(*collision.geometry).dim;
      return Shape::box(Eigen::Vector3d(dim.x, dim.y, dim.z), origin);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision.geometry);
      if (collision.name.rfind(kCapsulePrefix, 0) == 0) {
        return Shape::capsule(cylinder.radius, cylinder.length, origin);
      }
      return Shape::cylinder(cylinder.radius, cylinder.length, origin);
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*collision.geometry);
      if (!load_mesh) {
        throw std::invalid_argument(where + ": mesh '" + mesh.filename +
                                    "' needs a MeshLoader, none given");
      }
      Shape shape;
      shape.type = ShapeType::kConvexHull;
      shape.origin = origin;
      shape.hull = std::make_shared<const ConvexHull>(make_convex_hull(
          load_mesh(mesh.filename, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)),
          where + " mesh '" + mesh.filename + "'"));
      return shape;
    }
  }
  throw std::invalid_argument(where + ": unsupported geometry type");
}

LinkDescription link_from_urdf(const urdf::Link& link, const MeshLoader& load_mesh) {
  LinkDescription out;
  out.name = link.name;
  if (link.inertial) {
    out.mass = link.inertial->mass;
    if (!(out.mass >= 0.0)) {
      throw std::invalid_argument("URDF link '" + link.name + "': mass must be >= 0 (got " +
                                  std::to_string(out.mass) + ")");
    }
    const auto& in = *link.inertial;
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Isometry3d inertial_origin = to_isometry(in.origin);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
    Eigen::Matrix3d axes = solver.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    out.principal_inertia = solver.eigenvalues().cwiseMax(0.0);
    out.com_frame = inertial_origin;
    out.com_frame.linear() = inertial_origin.linear() * axes;
  }
  for (const auto& collision : link.collision_array) {
    // A capsule's cap spheres are part of the capsule rebuilt from its cylinder.
    if (!collision || collision->name.rfind(kCapsuleCapPrefix, 0) == 0) continue;
    out.collision.push_back(shape_from_urdf(*collision, link.name, load_mesh));
  }
  return out;
}

JointDescription joint_from_urdf(const urdf::Joint& joint, int parent_link) {
  JointDescription out;
  out.name = joint.name;
  out.parent_link = parent_link;
  out.origin = to_isometry(joint.parent_to_joint_origin_transform);
  out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::FIXED:
      out.type = JointType::kFixed;
      break;
    case urdf::Joint::REVOLUTE:
      out.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      out.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      out.type = JointType::kPrismatic;
      break;
    default:
      throw std::invalid_argument("URDF joint '" + joint.name +
                                  "': type must be fixed, revolute, continuous or prismatic");
  }
  if (out.movable()) {
    if (out.axis.norm() < 1e-9) {
      throw std::invalid_argument("URDF joint '" + joint.name + "': axis must be non-zero");
    }
    out.axis.normalize();
  }
  // Continuous joints keep their URDF limits for the position-target clamp, as PyBullet does.
  if (joint.limits && out.movable() && joint.limits->lower <= joint.limits->upper &&
      !(joint.limits->lower == 0.0 && joint.limits->upper == 0.0)) {
    out.has_limits = true;
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
  }
  return out;
}

void add_subtree(const urdf::Link& link, int parent_index, const MeshLoader& load_mesh,
                 BodyDescription& body) {
  const int index = static_cast<int>(body.links.size());
  body.links.push_back(link_from_urdf(link, load_mesh));
  if (parent_index >= 0) body.joints.push_back(joint_from_urdf(*link.parent_joint, parent_index));
  for (const auto& child : link.child_links) add_subtree(*child, index, load_mesh, body);
}

}  // namespace

Shape Shape::sphere(double radius, const Eigen::Isometry3d& origin) {
  if (!(radius > 0)) throw std::invalid_argument("sphere radius must be > 0");
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius = radius;
  s.origin = origin;
  return s;
}

Shape Shape::box(const Eigen::Vector3d& size, const Eigen::Isometry3d& origin) {
  if (!(size.minCoeff() > 0)) throw std::invalid_argument("box size must be > 0 in x, y and z");
  Shape s;
  s.type = ShapeType::kBox;
  s.box_size = size;
  s.origin = origin;
  return s;
}

Shape Shape::cylinder(double radius, double length, const Eigen::Isometry3d& origin) {
  if (!(radius > 0 && length > 0)) {
    throw std::invalid_argument("cylinder radius and length must be > 0");
  }
  Shape s;
  s.type = ShapeType::kCylinder;
  s.radius = radius;
  s.length = length;
  s.origin = origin;
  return s;
}

Shape Shape::capsule(double radius, double length, const Eigen::Isometry3d& origin) {
  if (!(radius > 0 && length >= 0)) {
    throw std::invalid_argument("capsule radius must be > 0 and length >= 0");
  }
  Shape s;
  s.type = ShapeType::kCapsule;
  s.radius = radius;
  s.length = length;
  s.origin = origin;
  return s;
}

Shape Shape::convex_hull(std::shared_ptr<const ConvexHull> hull, const Eigen::Isometry3d& origin) {
  if (!hull || hull->vertices.size() < 4) throw std::invalid_argument("convex hull is empty");
  Shape s;
  s.type = ShapeType::kConvexHull;
  s.hull = std::move(hull);
  s.origin = origin;
  return s;
}

double Shape::bounding_radius() const {
  switch (type) {
    case ShapeType::kSphere:
      return radius;
    case ShapeType::kBox:
      return 0.5 * box_size.norm();
    case ShapeType::kCylinder:
      return std::hypot(radius, 0.5 * length);
    case ShapeType::kCapsule:
      return radius + 0.5 * length;
    case ShapeType::kConvexHull: {
      double r = 0.0;
      for (const auto& v : hull->vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0.0;
}

Shape convex_prism(const std::vector<Eigen::Vector3d>& section, const Eigen::Vector3d& axis,
                   double from, double to, const std::string& what) {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : section) {
    points.push_back(p + from * axis);
    points.push_back(p + to * axis);
  }
  return Shape::convex_hull(std::make_shared<const ConvexHull>(make_convex_hull(points, what)),
                            Eigen::Isometry3d::Identity());
}

ConvexHull make_convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& what) {
  if (points.size() < 4) {
    throw std::invalid_argument(what + ": a convex hull needs at least 4 points (got " +
                                std::to_string(points.size()) + ")");
  }
  btConvexHullComputer computer;
  computer.compute(points.front().data(), sizeof(Eigen::Vector3d), static_cast<int>(points.size()),
                   0.0, 0.0);
  if (computer.faces.size() < 4) {
    throw std::invalid_argument(what + ": points are coplanar, no convex hull");
  }
  ConvexHull hull;
  hull.vertices.reserve(computer.vertices.size());
  for (int i = 0; i < computer.vertices.size(); ++i) {
    const btVector3& v = computer.vertices[i];
    hull.vertices.emplace_back(v.x(), v.y(), v.z());
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const std::size_t count_at = hull.faces.size();
    hull.faces.push_back(0);
    const btConvexHullComputer::Edge* edge = first;
    do {
      hull.faces.push_back(edge->getTargetVertex());
      ++hull.faces[count_at];
      edge = edge->getNextEdgeOfFace();
    } while (edge != first);
  }
  hull.num_faces = computer.faces.size();
  return hull;
}

int BodyDescription::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  throw std::invalid_argument("body '" + name + "': no link named '" + link_name + "'");
}

int BodyDescription::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  throw std::invalid_argument("body '" + name + "': no joint named '" + joint_name + "'");
}

BodyDescription parse_urdf(const std::string& urdf_text, const MeshLoader& load_mesh) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model || !model->getRoot()) {
    throw std::invalid_argument("URDF: could not parse the text (" +
                                std::to_string(urdf_text.size()) + " characters) as a robot");
  }
  BodyDescription body;
  body.name = model->getName();
  add_subtree(*model->getRoot(), -1, load_mesh, body);
  return body;
}

void attach_fixed_link(BodyDescription& body, const std::string& parent_link,
                       const Eigen::Isometry3d& offset, LinkDescription link,
                       const std::string& joint_name) {
  JointDescription joint;
  joint.name = joint_name;
  joint.type = JointType::kFixed;
  joint.parent_link = body.link_index(parent_link);
  joint.origin = offset;
  body.links.push_back(std::move(link));
  body.joints.push_back(joint);
}

void link_poses(const BodyDescription& body, const Eigen::Isometry3d& base_pose,
                const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) {
  if (q.size() != static_cast<Eigen::Index>(body.joints.size())) {
    throw std::invalid_argument("link_poses: q: wrong size: expected " +
                                std::to_string(body.joints.size()) + " (joints of '" + body.name +
                                "'), got " + std::to_string(q.size()));
  }
  poses.resize(body.links.size());
  poses[0] = base_pose;
  for (std::size_t j = 0; j < body.joints.size(); ++j) {
    const JointDescription& joint = body.joints[j];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == JointType::kPrismatic) {
      motion.translation() = joint.axis * q[j];
    } else if (joint.movable()) {
      motion.linear() = Eigen::AngleAxisd(q[j], joint.axis).toRotationMatrix();
    }
    poses[j + 1] = poses[joint.parent_link] * joint.origin * motion;
  }
}

}  // namespace assistive_sim
