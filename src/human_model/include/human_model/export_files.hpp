#pragma once
// Writes the body's URDF and its head mesh to disk, each through a temporary file in the same
// directory renamed into place, so a failure never leaves a half-written file.
#include <string>

#include "human_model/body.hpp"

namespace human_model {

struct ExportedFiles {
  std::string urdf_path;
  std::string head_mesh_path;  // next to the URDF: "<urdf stem>_head.obj"
};

/// Writes `urdf_path` and the head mesh beside it (the URDF refers to the mesh by its file name).
/// Throws std::runtime_error naming the path when a file cannot be written.
ExportedFiles export_urdf_files(const Body& body, const std::string& urdf_path);

}  // namespace human_model
