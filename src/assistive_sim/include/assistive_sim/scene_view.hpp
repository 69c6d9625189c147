#pragma once
// What a renderer needs to draw a task's scene: the Bullet world whose colliders it walks, the
// category of each collider entity (robot, tool, human, furniture, ...) and task markers (the
// mouth, bathing targets). The colliders' shapes become triangle meshes here, in one place for
// every task, so a task gets rendering by overriding Task::scene_view() in a few lines.
#include <Eigen/Geometry>
#include <string>
#include <vector>

class btCollisionObject;
class btCollisionShape;

namespace assistive_sim {

class World;

/// A point of interest drawn as a small sphere (not a collider).
struct SceneMarker {
  std::string name;  // e.g. "mouth", "target"; also the colour key of the renderer
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m
  double radius = 0.01;                                // m
};

/// A camera suggestion: eye and target in world coordinates.
struct SceneCamera {
  bool set = false;  // false: the renderer frames the robot and the person itself
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double vertical_fov_deg = 45.0;
};

/// A task's scene at this instant. `world` is null when the task does not render.
struct SceneView {
  const World* world = nullptr;
  /// Category of the colliders of entity e (their ColliderTag::entity) at index e: "robot",
  /// "tool", "human", "furniture", "food", "ground", ... An empty name, or an entity past the
  /// end, hides the colliders (helper bodies such as Feeding's kinematic spoon copy).
  std::vector<std::string> entity_categories;
  std::vector<SceneMarker> markers;
  SceneCamera camera;
};

/// Triangles in the frame of a collider.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
};

/// One visible collider of a scene at this instant.
struct SceneObject {
  const btCollisionObject* collider = nullptr;  // identity within an episode
  int entity = -1;
  int link = -1;
  std::string category;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world pose of the collider frame
};

/// The visible colliders of `view` in the world's order (a body taken out of the world, such as
/// an eaten food particle, is absent). Throws std::invalid_argument if view.world is null.
std::vector<SceneObject> scene_objects(const SceneView& view);

/// The shape of `collider` as triangles in its frame: boxes, spheres, capsules, cylinders,
/// convex hulls and compounds of them. `segments` sets the tessellation of round shapes (>= 3).
/// Throws std::invalid_argument for another shape type, naming it.
TriangleMesh collider_mesh(const btCollisionObject& collider, int segments = 16);
TriangleMesh shape_mesh(const btCollisionShape& shape, int segments = 16);

}  // namespace assistive_sim
