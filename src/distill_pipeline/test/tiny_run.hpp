#pragma once
// What the pipeline tests share: a request for the tiny Feeding preset, a scratch run directory
// per process, two copies of one run finished up to a stage, and a whole file's bytes.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/pipeline_config.hpp"

namespace distill_pipeline::testing {

/// The bytes of a file ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// An empty path under the temporary directory, unique to this process and `name`.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dp_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

/// A request to run the tiny Feeding preset (config/feeding/tiny.yaml) into `out`.
inline RunRequest tiny_request(const std::filesystem::path& out) {
  RunRequest request;
  request.config = load_pipeline_config(
      preset_path(DISTILL_PIPELINE_SOURCE_CONFIG_DIR, "feeding", "tiny"));
  request.out = out;
  return request;
}

/// Two scratch run directories ("<name>_reference", "<name>_resumed") holding copies of one tiny
/// run finished up to `stage`, for comparing a run resumed after an interruption with one never
/// interrupted.
struct TwinRuns {
  std::filesystem::path reference;
  std::filesystem::path resumed;
};

inline TwinRuns twin_runs_finished_up_to(const std::string& stage, const std::string& name) {
  const auto upstream = scratch_dir(name + "_upstream");
  RunRequest prepare = tiny_request(upstream);
  prepare.stop_after_stage = stage;
  run_pipeline(prepare);
  TwinRuns twins{scratch_dir(name + "_reference"), scratch_dir(name + "_resumed")};
  std::filesystem::copy(upstream, twins.reference, std::filesystem::copy_options::recursive);
  std::filesystem::copy(upstream, twins.resumed, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(upstream);
  return twins;
}

}  // namespace distill_pipeline::testing
