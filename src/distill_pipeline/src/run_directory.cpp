#include "distill_pipeline/run_directory.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "distill_pipeline/sha256.hpp"
#include "eval/atomic_file.hpp"

namespace distill_pipeline {

namespace {

constexpr const char* kConfigFile = "config.yaml";
constexpr const char* kManifestFile = "manifest.json";

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path root, const std::string& config_yaml,
                           bool overwrite)
    : root_(std::move(root)), config_hash_(sha256_hex(config_yaml)) {
  const std::filesystem::path config_path = root_ / kConfigFile;
  if (std::filesystem::exists(config_path)) {
    const std::string existing_hash = sha256_hex(eval::read_whole_file(config_path));
    if (existing_hash != config_hash_) {
      if (!overwrite) {
        throw std::invalid_argument(
            "run directory " + root_.string() + " holds a run with a different config (" +
            config_path.string() + " has hash " + existing_hash.substr(0, 12) + ", this run " +
            config_hash_.substr(0, 12) + "); choose another --out or pass --overwrite");
      }
      for (const auto& entry : std::filesystem::directory_iterator(root_)) {
        std::filesystem::remove_all(entry.path());
      }
    }
  } else if (std::filesystem::exists(root_) && !std::filesystem::is_empty(root_) && !overwrite) {
    throw std::invalid_argument("run directory " + root_.string() +
                                " is not empty and has no config.yaml; choose another --out or "
                                "pass --overwrite");
  } else if (std::filesystem::exists(root_)) {
    for (const auto& entry : std::filesystem::directory_iterator(root_)) {
      std::filesystem::remove_all(entry.path());
    }
  }
  if (!std::filesystem::exists(config_path)) eval::write_file_atomically(config_path, config_yaml);
  if (std::filesystem::exists(root_ / kManifestFile)) {
    read_manifest();
  } else {
    write_manifest();
  }
}

RunDirectory RunDirectory::open_existing(const std::filesystem::path& root) {
  const std::filesystem::path config_path = root / kConfigFile;
  if (!std::filesystem::exists(config_path)) {
    throw std::invalid_argument("run directory " + root.string() + " has no " + kConfigFile);
  }
  RunDirectory run;
  run.root_ = root;
  run.config_hash_ = sha256_hex(eval::read_whole_file(config_path));
  run.read_manifest();
  return run;
}

void RunDirectory::read_manifest() {
  const std::filesystem::path path = root_ / kManifestFile;
  stages_.clear();
  try {
    const nlohmann::json manifest = nlohmann::json::parse(eval::read_whole_file(path));
    for (const nlohmann::json& stage : manifest.at("stages")) {
      StageRecord record;
      record.name = stage.at("name").get<std::string>();
      record.config_hash = stage.at("config_hash").get<std::string>();
      record.checksums = stage.at("outputs").get<std::map<std::string, std::string>>();
      record.seconds = stage.at("seconds").get<double>();
      stages_.push_back(std::move(record));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("manifest " + path.string() + ": " + e.what());
  }
}

void RunDirectory::write_manifest() const {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageRecord& record : stages_) {
    stages.push_back({{"name", record.name},
                      {"config_hash", record.config_hash},
                      {"outputs", record.checksums},
                      {"seconds", record.seconds}});
  }
  const nlohmann::json manifest = {{"config_hash", config_hash_}, {"stages", stages}};
  eval::write_file_atomically(root_ / kManifestFile, manifest.dump(2) + "\n");
}

bool RunDirectory::finished(const std::string& stage) const {
  for (const StageRecord& record : stages_) {
    if (record.name != stage) continue;
    if (record.config_hash != config_hash_) return false;
    for (const auto& [relative, checksum] : record.checksums) {
      const std::filesystem::path output = root_ / relative;
      if (!std::filesystem::is_regular_file(output) || sha256_file_hex(output) != checksum) {
        return false;
      }
    }
    return true;
  }
  return false;
}

void RunDirectory::mark_finished(const std::string& stage, const std::vector<std::string>& outputs,
                                 double seconds) {
  StageRecord record;
  record.name = stage;
  record.config_hash = config_hash_;
  record.seconds = seconds;
  for (const std::string& relative : outputs) {
    const std::filesystem::path output = root_ / relative;
    if (!std::filesystem::is_regular_file(output)) {
      throw std::runtime_error("stage " + stage + ": expected output " + output.string() +
                               " was not written");
    }
    record.checksums[relative] = sha256_file_hex(output);
  }
  stages_.erase(std::remove_if(stages_.begin(), stages_.end(),
                               [&](const StageRecord& r) { return r.name == stage; }),
                stages_.end());
  stages_.push_back(std::move(record));
  write_manifest();
}

void RunDirectory::invalidate(const std::vector<std::string>& stages) {
  const auto named = [&](const StageRecord& r) {
    return std::find(stages.begin(), stages.end(), r.name) != stages.end();
  };
  if (std::none_of(stages_.begin(), stages_.end(), named)) return;
  stages_.erase(std::remove_if(stages_.begin(), stages_.end(), named), stages_.end());
  write_manifest();
}

}  // namespace distill_pipeline
