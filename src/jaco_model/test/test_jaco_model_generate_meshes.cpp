// The committed assets/meshes are what apps/jaco_model_generate_meshes writes today.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "jaco_model/asset_paths.hpp"
#include "jaco_model/mesh_io.hpp"
#include "test_support.hpp"

#ifndef JACO_MODEL_GENERATOR
#error "JACO_MODEL_GENERATOR must name the jaco_model_generate_meshes executable"
#endif

namespace {

namespace fs = std::filesystem;

TEST(GenerateMeshes, CommittedMeshesMatchTheGeneratorOutput) {
  const jaco_model::test_support::TemporaryPath directory("regenerated_meshes");
  const fs::path output = directory.str();
  fs::create_directories(output);
  const std::string command =
      std::string("\"") + JACO_MODEL_GENERATOR + "\" \"" + output.string() + "\" > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const fs::path committed = fs::path(jaco_model::assets_directory()) / "meshes";
  int compared = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(output)) {
    const fs::path name = entry.path().filename();
    SCOPED_TRACE(name.string());
    ASSERT_TRUE(fs::is_regular_file(committed / name)) << "not committed";
    const jaco_model::Mesh fresh = jaco_model::load_mesh(entry.path().string());
    const jaco_model::Mesh stored = jaco_model::load_mesh((committed / name).string());
    ASSERT_EQ(fresh.vertex_count(), stored.vertex_count());
    ASSERT_EQ(fresh.triangles, stored.triangles);
    EXPECT_LT((fresh.vertices - stored.vertices).cwiseAbs().maxCoeff(), 2e-6)
        << "regenerate with: jaco_model_generate_meshes src/jaco_model/assets/meshes";
    ++compared;
  }
  EXPECT_EQ(compared, 14);
}

}  // namespace
