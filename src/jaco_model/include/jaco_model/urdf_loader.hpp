#pragma once
// Building a Model from URDF with urdfdom.

#include <string>

#include "jaco_model/model.hpp"

namespace jaco_model {

/// Parses a URDF file. Mesh filenames are resolved by resolve_mesh_uri() relative to the file's
/// directory and must exist. Supported joints: fixed, revolute, continuous.
/// Throws std::invalid_argument naming the file and the problem: unreadable, not valid URDF
/// (with urdfdom's message), a missing mesh, an unsupported joint type, revolute limits with
/// lower > upper.
Model load_model(const std::string& urdf_path);

/// The same from URDF text: `source_name` names it in errors and `base_directory` resolves
/// relative mesh paths (generated models such as the human body use this).
Model load_model_from_string(const std::string& urdf_text, const std::string& source_name,
                             const std::string& base_directory);

}  // namespace jaco_model
