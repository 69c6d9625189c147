#pragma once
// The immutable description of an articulated robot: links, joints, limits and named frames.
// Built once by load_model() and shared const between threads; state lives in jaco_model::Data.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace jaco_model {

enum class JointType { kFixed, kRevolute, kContinuous };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit rotation axis in the joint frame
  int q_index = -1;                                 // index into q; -1 for a fixed joint
  double lower = 0.0;                               // rad; URDF <limit>, +-2 pi if continuous
  double upper = 0.0;                               // rad
  double velocity_limit = 0.0;                      // rad/s, as written in the URDF
  double effort_limit = 0.0;                        // N m, as written in the URDF
};

/// Visual or collision geometry of a link. Mesh paths are resolved to absolute file paths.
struct Geometry {
  enum class Shape { kMesh, kBox, kCylinder, kSphere };
  Shape shape = Shape::kMesh;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  std::string mesh_path;                                     // kMesh: absolute path
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();      // kMesh
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();        // kBox: edge lengths (m)
  double radius = 0.0;                                       // kCylinder, kSphere (m)
  double length = 0.0;                                       // kCylinder, along its z (m)
};

struct Inertial {
  double mass = 0.0;                                         // kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // about the centre of mass, link axes
};

struct Link {
  std::string name;
  int parent_joint = -1;          // -1 for the root link
  std::vector<int> child_joints;  // in URDF tree order
  Inertial inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  std::vector<int> support;  // movable joints from the root to this link, root first
};

/// A named placement attached to a link. Every link has a frame of its own name (identity
/// placement, frame id == link id); tool mounts and other points are added with add_frame().
struct Frame {
  std::string name;
  int link = -1;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  // in the link frame
};

/// Links and joints are numbered depth first from the root, children in URDF tree order, which is
/// PyBullet's numbering: joint j is PyBullet joint j, and link j + 1 is PyBullet link j (link 0 is
/// the root, PyBullet's base). q holds the movable joints in the same order.
struct Model {
  std::string name;    // URDF <robot name>
  std::string source;  // the URDF file (or the name given for URDF text), for error messages
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Frame> frames;
  int nq = 0;                    // number of movable joints
  std::vector<int> q_joints;     // (nq) joint id of each q entry
  Eigen::VectorXd lower_limits;  // (nq) rad
  Eigen::VectorXd upper_limits;  // (nq) rad

  int link_count() const { return static_cast<int>(links.size()); }
  int frame_count() const { return static_cast<int>(frames.size()); }

  /// Ids by name; each throws std::invalid_argument naming the model's file and the unknown name.
  int link_id(const std::string& link_name) const;
  int joint_id(const std::string& joint_name) const;
  int frame_id(const std::string& frame_name) const;

  /// Adds a frame on `link` and returns its id. Throws std::invalid_argument if the name is taken
  /// or the link id is out of range. Call while building the model, before sharing it.
  int add_frame(const std::string& frame_name, int link, const Eigen::Isometry3d& placement);

  /// Throws std::invalid_argument naming `what` if q is not a finite vector of size nq.
  void check_configuration(const Eigen::VectorXd& q, const char* what) const;
  /// Throws std::invalid_argument naming `what` if the frame id is out of range.
  void check_frame(int frame, const char* what) const;
};

}  // namespace jaco_model
