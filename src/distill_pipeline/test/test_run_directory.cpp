#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "distill_pipeline/run_directory.hpp"
#include "eval/atomic_file.hpp"

namespace {

std::filesystem::path fresh_run(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dp_run_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(RunDirectory, RecordsFinishedStagesWithChecksumsInTheManifest) {
  const auto root = fresh_run("manifest");
  {
    distill_pipeline::RunDirectory run(root, "task: feeding\n", false);
    EXPECT_FALSE(run.finished("ppo"));
    eval::write_file_atomically(run.path("ppo/final.safetensors"), "weights");
    run.mark_finished("ppo", {"ppo/final.safetensors"}, 1.5);
    EXPECT_TRUE(run.finished("ppo"));
  }
  distill_pipeline::RunDirectory reopened(root, "task: feeding\n", false);
  EXPECT_TRUE(reopened.finished("ppo"));
  std::ifstream in(root / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest.at("stages").at(0).at("name"), "ppo");
  EXPECT_EQ(manifest.at("stages")
                .at(0)
                .at("outputs")
                .at("ppo/final.safetensors")
                .get<std::string>()
                .size(),
            64u);
  std::filesystem::remove_all(root);
}

TEST(RunDirectory, AnAlteredOutputMakesItsStageRunAgain) {
  const auto root = fresh_run("altered");
  distill_pipeline::RunDirectory run(root, "a\n", false);
  eval::write_file_atomically(run.path("data/all.hdf5"), "x");
  run.mark_finished("collect", {"data/all.hdf5"}, 0.0);
  eval::write_file_atomically(run.path("data/all.hdf5"), "y");
  EXPECT_FALSE(run.finished("collect"));
  std::filesystem::remove(run.path("data/all.hdf5"));
  EXPECT_FALSE(run.finished("collect"));
  std::filesystem::remove_all(root);
}

TEST(RunDirectory, RefusesADifferentConfigUnlessOverwriting) {
  const auto root = fresh_run("refuse");
  {
    distill_pipeline::RunDirectory run(root, "seed: 1\n", false);
    eval::write_file_atomically(run.path("ppo/final.safetensors"), "weights");
    run.mark_finished("ppo", {"ppo/final.safetensors"}, 0.0);
  }
  EXPECT_THAT([&] { distill_pipeline::RunDirectory(root, "seed: 2\n", false); },
              testing::ThrowsMessage<std::invalid_argument>(testing::AllOf(
                  testing::HasSubstr("different config"), testing::HasSubstr("--overwrite"))));
  EXPECT_TRUE(std::filesystem::exists(root / "ppo/final.safetensors"));  // nothing touched
  distill_pipeline::RunDirectory replaced(root, "seed: 2\n", true);
  EXPECT_FALSE(replaced.finished("ppo"));
  EXPECT_FALSE(std::filesystem::exists(root / "ppo/final.safetensors"));
  std::filesystem::remove_all(root);
}

TEST(RunDirectory, RefusesANonEmptyDirectoryThatIsNoRun) {
  const auto root = fresh_run("foreign");
  eval::write_file_atomically(root / "thesis.tex", "precious");
  EXPECT_THAT([&] { distill_pipeline::RunDirectory(root, "a\n", false); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("no config.yaml")));
  EXPECT_TRUE(std::filesystem::exists(root / "thesis.tex"));
  std::filesystem::remove_all(root);
}

TEST(RunDirectory, InvalidatingForgetsExactlyTheNamedStages) {
  const auto root = fresh_run("invalidate");
  distill_pipeline::RunDirectory run(root, "a\n", false);
  for (const char* stage : {"ppo", "collect", "filter", "bc"}) run.mark_finished(stage, {}, 0.0);
  run.invalidate({"collect", "bc"});
  EXPECT_TRUE(run.finished("ppo"));
  EXPECT_FALSE(run.finished("collect"));
  EXPECT_TRUE(run.finished("filter"));
  EXPECT_FALSE(run.finished("bc"));
  // The manifest on disk says the same.
  const distill_pipeline::RunDirectory reopened =
      distill_pipeline::RunDirectory::open_existing(root);
  EXPECT_TRUE(reopened.finished("filter"));
  EXPECT_FALSE(reopened.finished("collect"));
  std::filesystem::remove_all(root);
}

TEST(RunDirectory, OpenExistingNeedsAConfigAndAReadableManifest) {
  const auto root = fresh_run("existing");
  EXPECT_THAT(
      [&] { distill_pipeline::RunDirectory::open_existing(root); },
      testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("has no config.yaml")));
  { distill_pipeline::RunDirectory run(root, "a\n", false); }
  eval::write_file_atomically(root / "manifest.json", "{ broken");
  EXPECT_THAT([&] { distill_pipeline::RunDirectory::open_existing(root); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("manifest")));
  std::filesystem::remove_all(root);
}

}  // namespace
