#pragma once
// The immutable description of an articulated body (robot, human, prop), parsed once from URDF
// and shared read-only by every env that instantiates it. Collision meshes become convex hulls
// here, so no mesh work happens when a body is instantiated or stepped.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace assistive_sim {

/// A convex polytope: vertices plus faces in FCL's layout (count, then that many vertex ids).
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> faces;  // flattened (n, i_0 .. i_{n-1}) per face
  int num_faces = 0;
};

/// Computes the convex hull of `points` (at least 4, not coplanar); throws std::invalid_argument.
ConvexHull make_convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& what);

enum class ShapeType { kSphere, kBox, kCylinder, kCapsule, kConvexHull };

/// One collision primitive of a link, in the link's URDF frame.
struct Shape {
  ShapeType type = ShapeType::kSphere;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  double radius = 0.0;                                       // sphere, cylinder
  double length = 0.0;  // cylinder, capsule (cylindrical part): along the shape's z
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // box: full extents
  std::shared_ptr<const ConvexHull> hull;              // convex hull, in the shape frame

  static Shape sphere(double radius, const Eigen::Isometry3d& origin);
  static Shape box(const Eigen::Vector3d& size, const Eigen::Isometry3d& origin);
  static Shape cylinder(double radius, double length, const Eigen::Isometry3d& origin);
  static Shape capsule(double radius, double length, const Eigen::Isometry3d& origin);
  static Shape convex_hull(std::shared_ptr<const ConvexHull> hull, const Eigen::Isometry3d& origin);
  /// Radius of a sphere about the shape origin that contains the shape.
  double bounding_radius() const;
};

/// A convex prism in its link frame: the hull of each point of `section` moved to `from` and to
/// `to` along the unit `axis` (section points lie at 0 along it); throws std::invalid_argument
/// naming `what` as make_convex_hull does.
Shape convex_prism(const std::vector<Eigen::Vector3d>& section, const Eigen::Vector3d& axis,
                   double from, double to, const std::string& what);

struct LinkDescription {
  std::string name;
  double mass = 0.0;  // kg; 0 for a link without <inertial>
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // kg m^2, about com_frame axes
  Eigen::Isometry3d com_frame = Eigen::Isometry3d::Identity();  // principal frame in link frame
  std::vector<Shape> collision;
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// The joint whose child is links[index + 1].
struct JointDescription {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = 0;                                       // index into links, < child
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in parent frame at q=0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the child frame
  bool has_limits = false;
  double lower = 0.0, upper = 0.0;  // rad or m, used when has_limits
  bool movable() const { return type != JointType::kFixed; }
};

/// Links with parents before children (depth-first from the root links[0] as parsed; attached
/// links are appended); joints[i] connects links[i + 1] to its parent.
struct BodyDescription {
  std::string name;
  std::vector<LinkDescription> links;
  std::vector<JointDescription> joints;

  /// Index of the named link or joint; throws std::invalid_argument listing the body.
  int link_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;
};

/// Returns the hull vertices of a mesh file, already multiplied by `scale`.
using MeshLoader = std::function<std::vector<Eigen::Vector3d>(const std::string& filename,
                                                              const Eigen::Vector3d& scale)>;

/// Parses URDF text. Mesh collisions are loaded with `load_mesh` and turned into one convex hull
/// each; without a loader a mesh collision throws. URDF has no capsule: a <cylinder> collision
/// named "capsule:NAME" becomes a capsule and its <sphere> caps named "capsule_cap:NAME" are
/// dropped (human_model's convention). Throws std::invalid_argument on bad URDF.
BodyDescription parse_urdf(const std::string& urdf_text, const MeshLoader& load_mesh = {});

/// Appends `link` to `body`, welded to `parent_link` at `offset` (a fixed joint named
/// `joint_name`).
void attach_fixed_link(BodyDescription& body, const std::string& parent_link,
                       const Eigen::Isometry3d& offset, LinkDescription link,
                       const std::string& joint_name);

/// Forward kinematics: world pose of every link for joint positions `q` (one entry per joint,
/// fixed joints ignored). `poses` is resized to links.size().
void link_poses(const BodyDescription& body, const Eigen::Isometry3d& base_pose,
                const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses);

}  // namespace assistive_sim
