#pragma once
// Reading meshes through assimp and writing OBJ files.

#include <Eigen/Core>
#include <string>

#include "jaco_model/mesh.hpp"

namespace jaco_model {

/// Loads every triangle of a mesh file that assimp reads (OBJ, STL, COLLADA, ...), with node
/// transforms (and so COLLADA unit scaling) applied, then multiplied per axis by `scale` (the URDF
/// <mesh scale>). Polygons are triangulated; points and lines are dropped.
/// Throws std::invalid_argument naming the file: missing, unreadable by assimp (with assimp's
/// message), or without any triangle.
Mesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Writes `mesh` as a Wavefront OBJ file, one `o` group per part (one group "mesh" if it has no
/// parts), `comment` as its first line(s). Throws std::invalid_argument if the parts do not cover
/// the triangles in order.
/// Writes a temporary file beside `path` and renames it, so a failed write leaves no partial file.
/// Throws std::runtime_error naming the file if it cannot be written.
void write_obj(const Mesh& mesh, const std::string& path, const std::string& comment);

}  // namespace jaco_model
