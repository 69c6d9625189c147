#pragma once
// A triangle mesh in metres: what load_mesh() returns and the parametric shapes build.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace jaco_model {

/// A named run of triangles, one per sub-object of the source file (an OBJ `o`/`g` group, a
/// COLLADA node). Bullet users build one convex hull per part, as PyBullet does for OBJ files.
struct MeshPart {
  std::string name;
  int first_triangle = 0;
  int triangle_count = 0;
};

struct Mesh {
  Eigen::Matrix3Xd vertices;   // (3, nv) positions in metres, in the mesh's own frame
  Eigen::Matrix3Xi triangles;  // (3, nt) vertex indices, counter-clockwise seen from outside
  std::vector<MeshPart> parts;

  int vertex_count() const { return static_cast<int>(vertices.cols()); }
  int triangle_count() const { return static_cast<int>(triangles.cols()); }
  /// Axis-aligned bounds of the vertices; empty for an empty mesh.
  Eigen::AlignedBox3d bounding_box() const;
  /// Appends `other` as one more part named `part_name`, its vertices moved by `transform`.
  void append(const Mesh& other, const std::string& part_name,
              const Eigen::Isometry3d& transform = Eigen::Isometry3d::Identity());
};

}  // namespace jaco_model
