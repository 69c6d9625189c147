#include "jaco_model/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace jaco_model {
namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// Appends the triangles of every mesh under `node`, placed by the accumulated node transform.
void collect_node(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent_transform,
                  const Eigen::Vector3d& scale, Mesh& out) {
  const Eigen::Matrix4d transform = parent_transform * to_eigen(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& source = *scene.mMeshes[node.mMeshes[k]];
    Mesh part;
    part.vertices.resize(3, source.mNumVertices);
    for (unsigned v = 0; v < source.mNumVertices; ++v) {
      const aiVector3D& p = source.mVertices[v];
      const Eigen::Vector4d placed = transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      part.vertices.col(v) = placed.head<3>().cwiseProduct(scale);
    }
    int triangle_count = 0;
    for (unsigned f = 0; f < source.mNumFaces; ++f)
      triangle_count += source.mFaces[f].mNumIndices == 3;
    part.triangles.resize(3, triangle_count);
    int t = 0;
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;
      part.triangles.col(t++) << static_cast<int>(face.mIndices[0]),
          static_cast<int>(face.mIndices[1]), static_cast<int>(face.mIndices[2]);
    }
    if (scale.prod() < 0.0) part.triangles.row(1).swap(part.triangles.row(2));
    std::string name = node.mName.length > 0 ? node.mName.C_Str() : source.mName.C_Str();
    out.append(part, name);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect_node(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

Mesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument("mesh " + path + ": file not found");
  if (!(scale.array().abs() > 0.0).all() || !scale.allFinite())
    throw std::invalid_argument("mesh " + path +
                                ": scale must be finite and non-zero on every axis");
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::invalid_argument("mesh " + path +
                                ": assimp cannot read it: " + importer.GetErrorString());
  Mesh mesh;
  collect_node(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, mesh);
  if (mesh.triangle_count() == 0)
    throw std::invalid_argument("mesh " + path + ": contains no triangles");
  return mesh;
}

void write_obj(const Mesh& mesh, const std::string& path, const std::string& comment) {
  std::vector<MeshPart> parts = mesh.parts;
  if (parts.empty()) parts.push_back({"mesh", 0, mesh.triangle_count()});
  int covered = 0;
  for (const MeshPart& part : parts) {
    if (part.first_triangle != covered || part.triangle_count < 0)
      throw std::invalid_argument("write_obj " + path + ": part '" + part.name +
                                  "' does not start where the previous part ends (triangle " +
                                  std::to_string(covered) + ")");
    covered += part.triangle_count;
  }
  if (covered != mesh.triangle_count())
    throw std::invalid_argument("write_obj " + path + ": parts cover " + std::to_string(covered) +
                                " of " + std::to_string(mesh.triangle_count()) + " triangles");
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("write_obj " + path + ": cannot open " + temporary);
    std::string line;
    for (char c : comment + "\n") {
      if (c == '\n') {
        out << "# " << line << '\n';
        line.clear();
      } else {
        line += c;
      }
    }
    char buffer[96];
    for (Eigen::Index i = 0; i < mesh.vertices.cols(); ++i) {
      std::snprintf(buffer, sizeof(buffer), "v %.6f %.6f %.6f\n", mesh.vertices(0, i),
                    mesh.vertices(1, i), mesh.vertices(2, i));
      out << buffer;
    }
    for (const MeshPart& part : parts) {
      out << "o " << part.name << '\n';
      for (int t = part.first_triangle; t < part.first_triangle + part.triangle_count; ++t)
        out << "f " << mesh.triangles(0, t) + 1 << ' ' << mesh.triangles(1, t) + 1 << ' '
            << mesh.triangles(2, t) + 1 << '\n';
    }
    if (!out) {
      out.close();
      std::filesystem::remove(temporary);
      throw std::runtime_error("write_obj " + path + ": write failed");
    }
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace jaco_model
