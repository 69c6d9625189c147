#include "jaco_model/asset_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

// Set by CMakeLists.txt: the assets directory after `install`, and in the source tree.
#ifndef JACO_MODEL_INSTALL_ASSETS_DIR
#error "JACO_MODEL_INSTALL_ASSETS_DIR must be defined by the build"
#endif
#ifndef JACO_MODEL_SOURCE_ASSETS_DIR
#error "JACO_MODEL_SOURCE_ASSETS_DIR must be defined by the build"
#endif

namespace jaco_model {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> environment_prefixes() {
  std::vector<std::string> prefixes;
  for (const char* variable : {"AMENT_PREFIX_PATH", "CMAKE_PREFIX_PATH"}) {
    const char* value = std::getenv(variable);
    if (value == nullptr) continue;
    std::stringstream list(value);
    std::string prefix;
    while (std::getline(list, prefix, ':'))
      if (!prefix.empty()) prefixes.push_back(prefix);
  }
  return prefixes;
}

std::string package_directory(const std::string& package, const std::string& uri) {
  if (package == "jaco_model") return fs::path(assets_directory()).parent_path().string();
  for (const std::string& prefix : environment_prefixes()) {
    const fs::path candidate = fs::path(prefix) / "share" / package;
    if (fs::is_directory(candidate)) return candidate.string();
  }
  throw std::invalid_argument(
      "mesh uri " + uri + ": package '" + package +
      "' not found under share/ of $AMENT_PREFIX_PATH or $CMAKE_PREFIX_PATH");
}

}  // namespace

std::string assets_directory() {
  if (const char* from_environment = std::getenv("JACO_MODEL_ASSETS_DIR")) {
    if (!fs::is_directory(from_environment))
      throw std::runtime_error(std::string("JACO_MODEL_ASSETS_DIR=") + from_environment +
                               " is not a directory");
    return from_environment;
  }
  for (const char* candidate : {JACO_MODEL_INSTALL_ASSETS_DIR, JACO_MODEL_SOURCE_ASSETS_DIR})
    if (fs::is_regular_file(fs::path(candidate) / "j2s7s300.urdf")) return candidate;
  throw std::runtime_error(std::string("jaco_model assets not found: looked in ") +
                           JACO_MODEL_INSTALL_ASSETS_DIR + " and " + JACO_MODEL_SOURCE_ASSETS_DIR +
                           "; set JACO_MODEL_ASSETS_DIR");
}

std::string default_urdf_path() {
  return (fs::path(assets_directory()) / "j2s7s300.urdf").string();
}

std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_directory) {
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  if (uri.compare(0, package_scheme.size(), package_scheme) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
      throw std::invalid_argument("mesh uri " + uri + ": expected package://PACKAGE/PATH");
    return (fs::path(package_directory(rest.substr(0, slash), uri)) / rest.substr(slash + 1))
        .string();
  }
  const fs::path path = uri.compare(0, file_scheme.size(), file_scheme) == 0
                            ? fs::path(uri.substr(file_scheme.size()))
                            : fs::path(uri);
  return path.is_absolute() ? path.string() : (fs::path(urdf_directory) / path).string();
}

}  // namespace jaco_model
