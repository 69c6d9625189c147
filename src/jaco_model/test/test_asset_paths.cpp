#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "jaco_model/asset_paths.hpp"

namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(AssetPaths, DefaultUrdfPathPointsAtTheJacoUrdf) {
  const fs::path path = jaco_model::default_urdf_path();
  EXPECT_EQ(path.filename(), "j2s7s300.urdf");
  EXPECT_TRUE(fs::is_regular_file(path));
  EXPECT_TRUE(fs::is_directory(path.parent_path() / "meshes"));
}

TEST(AssetPaths, MeshUrisResolveRelativeAbsoluteFileAndPackageForms) {
  EXPECT_EQ(jaco_model::resolve_mesh_uri("meshes/a.obj", "/robots/jaco"),
            "/robots/jaco/meshes/a.obj");
  EXPECT_EQ(jaco_model::resolve_mesh_uri("/abs/a.obj", "/robots/jaco"), "/abs/a.obj");
  EXPECT_EQ(jaco_model::resolve_mesh_uri("file:///abs/a.obj", "/robots/jaco"), "/abs/a.obj");
  const std::string packaged =
      jaco_model::resolve_mesh_uri("package://jaco_model/assets/meshes/j2s7s300_link_1.obj", "/x");
  EXPECT_TRUE(fs::is_regular_file(packaged)) << packaged;
}

TEST(AssetPaths, UnknownPackageNamesTheUri) {
  EXPECT_THAT(
      [] { jaco_model::resolve_mesh_uri("package://no_such_package/m.obj", "/x"); },
      ThrowsMessage<std::invalid_argument>(testing::AllOf(
          HasSubstr("package://no_such_package/m.obj"), HasSubstr("'no_such_package' not found"))));
  EXPECT_THROW(jaco_model::resolve_mesh_uri("package://", "/x"), std::invalid_argument);
}

TEST(AssetPaths, EnvironmentVariableOverridesTheAssetsDirectory) {
  const std::string directory = fs::temp_directory_path().string();
  ::setenv("JACO_MODEL_ASSETS_DIR", directory.c_str(), 1);
  EXPECT_EQ(jaco_model::assets_directory(), directory);
  ::setenv("JACO_MODEL_ASSETS_DIR", "/nonexistent/assets", 1);
  EXPECT_THROW(jaco_model::assets_directory(), std::runtime_error);
  ::unsetenv("JACO_MODEL_ASSETS_DIR");
  EXPECT_NE(jaco_model::assets_directory(), directory);
}

}  // namespace
