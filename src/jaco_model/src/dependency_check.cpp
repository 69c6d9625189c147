#include "jaco_model/dependency_check.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stdexcept>
#include <urdf_parser/urdf_parser.h>

namespace jaco_model {
int urdf_joint_count_check(const std::string& urdf_text) {
  const auto model = urdf::parseURDF(urdf_text);
  if (!model) throw std::invalid_argument("urdf_joint_count_check: URDF text does not parse");
  return static_cast<int>(model->joints_.size());
}

int assimp_vertex_count_check(const std::string& obj_text) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(obj_text.data(), obj_text.size(),
                                                     aiProcess_JoinIdenticalVertices, "obj");
  if (!scene || scene->mNumMeshes == 0)
    throw std::invalid_argument(std::string("assimp_vertex_count_check: ") + importer.GetErrorString());
  return static_cast<int>(scene->mMeshes[0]->mNumVertices);
}
}  // namespace jaco_model
