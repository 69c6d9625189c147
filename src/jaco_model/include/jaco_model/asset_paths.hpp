#pragma once
// Where the package's assets are and how URDF mesh filenames become file paths.

#include <string>

namespace jaco_model {

/// The directory holding j2s7s300.urdf and meshes/: $JACO_MODEL_ASSETS_DIR if set, else the
/// installed share/jaco_model/assets if it exists, else the source tree's assets (tests, builds
/// that are not installed). Throws std::runtime_error if none exists.
std::string assets_directory();

/// assets_directory() + "/j2s7s300.urdf".
std::string default_urdf_path();

/// A URDF mesh filename as a file path: "package://NAME/rest" is looked up as share/NAME/rest under
/// each prefix of $AMENT_PREFIX_PATH and $CMAKE_PREFIX_PATH (jaco_model itself as the parent of
/// assets_directory()), "file://" is stripped, and a relative path is taken relative to
/// `urdf_directory`. Throws std::invalid_argument naming the URI if a package is not found.
std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_directory);

}  // namespace jaco_model
