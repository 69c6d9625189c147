#include "jaco_model/mesh.hpp"

namespace jaco_model {

Eigen::AlignedBox3d Mesh::bounding_box() const {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) box.extend(vertices.col(i));
  return box;
}

void Mesh::append(const Mesh& other, const std::string& part_name,
                  const Eigen::Isometry3d& transform) {
  const Eigen::Index vertex_offset = vertices.cols();
  const Eigen::Index triangle_offset = triangles.cols();
  vertices.conservativeResize(3, vertex_offset + other.vertices.cols());
  vertices.rightCols(other.vertices.cols()) = transform * other.vertices;
  triangles.conservativeResize(3, triangle_offset + other.triangles.cols());
  triangles.rightCols(other.triangles.cols()) =
      other.triangles.array() + static_cast<int>(vertex_offset);
  parts.push_back(
      {part_name, static_cast<int>(triangle_offset), static_cast<int>(other.triangles.cols())});
}

}  // namespace jaco_model
