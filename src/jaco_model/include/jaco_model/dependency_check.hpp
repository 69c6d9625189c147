#pragma once
#include <string>
// Proves the package's third-party dependencies are found and linked (replaced as the package grows).
namespace jaco_model {
/// Parses URDF text with urdfdom and returns the number of joints; throws on a parse failure.
int urdf_joint_count_check(const std::string& urdf_text);
/// Loads a mesh from memory with assimp (an OBJ string) and returns its vertex count.
int assimp_vertex_count_check(const std::string& obj_text);
}  // namespace jaco_model
