#include "human_model/export_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "human_model/urdf_export.hpp"

namespace human_model {
namespace {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error("cannot write '" + path.string() + "'");
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw std::runtime_error("cannot write '" + path.string() + "': " + error.message());
  }
}

}  // namespace

ExportedFiles export_urdf_files(const Body& body, const std::string& urdf_path) {
  const fs::path urdf(urdf_path);
  if (urdf.filename().empty()) {
    throw std::invalid_argument("export_urdf_files: '" + urdf_path + "' names no file");
  }
  const fs::path mesh = urdf.parent_path() / (urdf.stem().string() + "_head.obj");
  UrdfOptions options;
  options.head_mesh_filename = mesh.filename().string();
  write_atomically(mesh, unit_sphere_obj());
  write_atomically(urdf, to_urdf(body, options));
  return {urdf.string(), mesh.string()};
}

}  // namespace human_model
