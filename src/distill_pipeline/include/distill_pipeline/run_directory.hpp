#pragma once
// The run directory runs/NAME/{config.yaml, manifest.json, ppo/, data/, ddpm/, eval/}: which
// config it belongs to, which stages are finished, and the checksums of their outputs.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace distill_pipeline {

/// A finished stage as recorded in manifest.json.
struct StageRecord {
  std::string name;
  std::string config_hash;                       // SHA-256 of config.yaml when it finished
  std::map<std::string, std::string> checksums;  // output path (relative to the run) -> SHA-256
  double seconds = 0.0;                          // wall time of the stage
};

class RunDirectory {
 public:
  /// Opens `root` for the config whose canonical YAML is `config_yaml`. A new or empty directory
  /// gets config.yaml and an empty manifest. An existing run with a different config is refused
  /// with std::invalid_argument unless `overwrite`, which deletes its contents first.
  RunDirectory(std::filesystem::path root, const std::string& config_yaml, bool overwrite);

  /// Opens an existing run for reading (the report command); throws std::invalid_argument if
  /// `root` holds no config.yaml or an unreadable manifest.
  static RunDirectory open_existing(const std::filesystem::path& root);

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path path(const std::string& relative) const { return root_ / relative; }
  const std::string& config_hash() const { return config_hash_; }

  /// True if the manifest records `stage` for this config and every recorded output still has
  /// its checksum (a deleted or altered output makes the stage run again).
  bool finished(const std::string& stage) const;
  /// Records `stage` with the checksums of `outputs` (paths relative to the run) and rewrites the
  /// manifest atomically. Throws std::runtime_error if an output is missing.
  void mark_finished(const std::string& stage, const std::vector<std::string>& outputs,
                     double seconds);
  /// Forgets the named stages (their inputs are about to change); others keep their records.
  void invalidate(const std::vector<std::string>& stages);

  const std::vector<StageRecord>& stages() const { return stages_; }

 private:
  RunDirectory() = default;
  void read_manifest();
  void write_manifest() const;

  std::filesystem::path root_;
  std::string config_hash_;
  std::vector<StageRecord> stages_;
};

}  // namespace distill_pipeline
