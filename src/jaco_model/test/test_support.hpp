#pragma once
// Shared fixtures for the jaco_model tests.

#include <unistd.h>

#include <filesystem>
#include <string>

#include "jaco_model/jaco_model.hpp"

namespace jaco_model::test_support {

/// The installed-or-source j2s7s300 with tool frames, loaded once.
inline const Model& jaco() {
  static const Model model = jaco::load_jaco_model();
  return model;
}

/// A file path in the temporary directory, unique to this test process (ctest runs tests in
/// parallel), removed with everything under it when the object goes out of scope.
class TemporaryPath {
 public:
  explicit TemporaryPath(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("jaco_model_test_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {}
  ~TemporaryPath() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;
  const std::string& str() const { return path_; }

 private:
  std::string path_;
};

/// Angle of the rotation taking `b` to `a`.
inline double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

}  // namespace jaco_model::test_support
