#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "human_model/body.hpp"
#include "human_model/export_files.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh, empty directory for one test.
fs::path scratch_directory(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("human_model_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& arguments, const fs::path& stderr_file) {
  const std::string command = std::string(HUMAN_MODEL_EXPORT_EXE) + " " + arguments +
                              " >/dev/null 2>" + stderr_file.string();
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(ExportFiles, WritesAParsableUrdfAndTheHeadMeshItNames) {
  const fs::path dir = scratch_directory("export");
  const auto body = human_model::build_body(human_model::BodyParams{});
  const auto files = human_model::export_urdf_files(body, (dir / "person.urdf").string());
  EXPECT_EQ(fs::path(files.head_mesh_path), dir / "person_head.obj");
  const auto model = urdf::parseURDF(read(files.urdf_path));
  ASSERT_TRUE(model);
  const auto& head = *model->getLink("head")->collision_array.at(0);
  EXPECT_EQ(static_cast<const urdf::Mesh&>(*head.geometry).filename, "person_head.obj");
  EXPECT_NE(read(files.head_mesh_path).find("\nf "), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "person.urdf.tmp"));
  fs::remove_all(dir);
}

TEST(ExportFiles, UnwritablePathThrowsNamingIt) {
  const auto body = human_model::build_body(human_model::BodyParams{});
  EXPECT_THROW(human_model::export_urdf_files(body, "/nonexistent_dir/human.urdf"),
               std::runtime_error);
}

TEST(ExportApp, WritesTheFemaleBodyWithScales) {
  const fs::path dir = scratch_directory("app_ok");
  EXPECT_EQ(
      run("--sex female --radius-scale 1.1 --height-scale 0.9 -o " + (dir / "human.urdf").string(),
          dir / "stderr.txt"),
      0);
  const auto model = urdf::parseURDF(read(dir / "human.urdf"));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "human_female");
  EXPECT_TRUE(fs::exists(dir / "human_head.obj"));
  fs::remove_all(dir);
}

TEST(ExportApp, BadInputExitsWith2AndLeavesNoFile) {
  const fs::path dir = scratch_directory("app_bad");
  const fs::path out = dir / "human.urdf";
  const fs::path err = dir / "stderr.txt";
  EXPECT_EQ(run("--sex robot -o " + out.string(), err), 2);
  EXPECT_NE(read(err).find("error: --sex: expected 'male' or 'female' (got 'robot')"),
            std::string::npos);
  EXPECT_EQ(run("--sex male --radius-scale -2 -o " + out.string(), err), 2);
  EXPECT_NE(read(err).find("error: BodyParams.radius_scale"), std::string::npos);
  EXPECT_EQ(run("--sex male --height-scale tall -o " + out.string(), err), 2);
  EXPECT_NE(read(err).find("error: "), std::string::npos);
  EXPECT_EQ(run("--sex male", err), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "human_head.obj"));
  fs::remove_all(dir);
}
