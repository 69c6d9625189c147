#pragma once
// Reads one YAML mapping field by field, with errors that name the file, the dotted field path,
// what was expected and what was found; unknown fields (typos) are errors too.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace distill_pipeline {

class YamlFields {
 public:
  /// `node` must be a mapping; `file` and `path` (e.g. "ppo") only shape error messages.
  YamlFields(const YAML::Node& node, std::string file, std::string path);

  /// An integer in [min, max].
  long long integer(const std::string& key, long long min, long long max);
  /// A finite number in [min, max].
  double number(const std::string& key, double min, double max);
  bool boolean(const std::string& key);
  std::string text(const std::string& key);
  /// A non-empty list of integers, each in [min, max].
  std::vector<long long> integers(const std::string& key, long long min, long long max);
  /// Whether `key` is present (for optional sections); does not count as reading it.
  bool has(const std::string& key) const;
  /// The nested mapping `key`.
  YamlFields section(const std::string& key);

  /// Throws std::invalid_argument for the first key that no accessor asked for.
  void reject_unknown() const;

  /// "config FILE: PATH.KEY"
  std::string where(const std::string& key) const;

 private:
  YAML::Node require(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace distill_pipeline
