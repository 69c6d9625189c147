#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "eval/atomic_file.hpp"

namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("eval_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(WriteFileAtomically, CreatesReplacesAndLeavesNoTemporaryFile) {
  const auto dir = fresh_directory("atomic");
  const auto path = dir / "sub" / "report.md";
  eval::write_file_atomically(path, "first");
  EXPECT_EQ(read(path), "first");
  eval::write_file_atomically(path, "second");
  EXPECT_EQ(read(path), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(path.parent_path()),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(dir);
}

TEST(WriteFileAtomically, LeavesTheTargetUntouchedWhenTheRenameFails) {
  const auto dir = fresh_directory("atomic_fail");
  const auto target = dir / "occupied";
  std::filesystem::create_directories(target /
                                      "child");  // a non-empty directory cannot be replaced
  EXPECT_THAT([&] { eval::write_file_atomically(target, "x"); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("occupied")));
  EXPECT_TRUE(std::filesystem::is_directory(target / "child"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(dir);
}

TEST(ReadWholeFile, ReturnsTheBytesWrittenAndNamesAMissingFile) {
  const auto dir = fresh_directory("read_whole");
  const auto path = dir / "episodes.csv";
  const std::string contents("seed,success\n1,1\n\0binary", 24);
  eval::write_file_atomically(path, contents);
  EXPECT_EQ(eval::read_whole_file(path), contents);
  EXPECT_THROW(
      {
        try {
          eval::read_whole_file(dir / "missing.csv");
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(),
                      testing::HasSubstr("cannot read " + (dir / "missing.csv").string()));
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(eval::read_whole_file(dir), std::invalid_argument);  // a directory
  std::filesystem::remove_all(dir);
}

}  // namespace
