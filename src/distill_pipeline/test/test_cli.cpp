#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "distill_pipeline/cli.hpp"

namespace {

const std::string kConfigDir = DISTILL_PIPELINE_SOURCE_CONFIG_DIR;

struct Outcome {
  int status;
  std::string out;
  std::string err;
};

Outcome cli(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "distill_pipeline");
  std::vector<const char*> argv;
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status =
      distill_pipeline::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

std::filesystem::path scratch(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dp_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

TEST(Cli, HelpDescribesTheCommandsAndTheirOptions) {
  Outcome help = cli({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::AllOf(testing::HasSubstr("run"), testing::HasSubstr("report"),
                                       testing::HasSubstr("quick preset on Feeding")));
  help = cli({"run", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::AllOf(testing::HasSubstr("--preset"), testing::HasSubstr("--seed"),
                                       testing::HasSubstr("--overwrite")));
  help = cli({"report", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, testing::HasSubstr("run_dir"));
}

TEST(Cli, BadInputPrintsAnErrorAndExitsWithStatusTwo) {
  const auto out = scratch("bad_input");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"run", "--task", "cooking", "--out", out.string(), "--config-dir", kConfigDir},
       "error: unknown task 'cooking'"},
      {{"run", "--preset", "huge", "--out", out.string(), "--config-dir", kConfigDir},
       "error: unknown preset 'huge'"},
      {{"run", "--no-such-flag"}, "error: "},
      {{"run", "--seed", "minus"}, "error: "},
      {{"run", "--config", (out / "missing.yaml").string(), "--out", out.string()},
       "cannot open the file"},
      {{"report", out.string()}, "error: run directory " + out.string() + " has no config.yaml"},
      {{"dance"}, "error: "}};
  for (const auto& [arguments, message] : cases) {
    const Outcome outcome = cli(arguments);
    EXPECT_EQ(outcome.status, 2) << arguments[0] << " "
                                 << (arguments.size() > 1 ? arguments[1] : "");
    EXPECT_THAT(outcome.err, testing::HasSubstr(message));
  }
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing was created
}

TEST(Cli, MalformedYamlNamesTheFile) {
  const auto dir = scratch("yaml");
  std::filesystem::create_directories(dir);
  const auto config = dir / "mine.yaml";
  std::ofstream(config) << "task: feeding\nppo: [\n";
  const Outcome outcome =
      cli({"run", "--config", config.string(), "--out", (dir / "run").string()});
  EXPECT_EQ(outcome.status, 2);
  EXPECT_THAT(outcome.err, testing::HasSubstr("config " + config.string() + ": not valid YAML"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, RefusesARunDirectoryOfAnotherConfigAndLeavesItIntact) {
  const auto out = scratch("other_config");
  std::filesystem::create_directories(out);
  std::ofstream(out / "config.yaml") << "task: feeding\npreset: someone-else\n";
  const Outcome outcome =
      cli({"run", "--preset", "tiny", "--out", out.string(), "--config-dir", kConfigDir});
  EXPECT_EQ(outcome.status, 2);
  EXPECT_THAT(outcome.err, testing::HasSubstr("different config"));
  std::ifstream in(out / "config.yaml");
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), "task: feeding\npreset: someone-else\n");
  EXPECT_FALSE(std::filesystem::exists(out / "manifest.json"));
  std::filesystem::remove_all(out);
}

}  // namespace
