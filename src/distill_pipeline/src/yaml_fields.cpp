#include "distill_pipeline/yaml_fields.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace distill_pipeline {

namespace {

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

YamlFields::YamlFields(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw std::invalid_argument("config " + file_ + ": " + (path_.empty() ? "the file" : path_) +
                                " must be a mapping of fields (got " + shown(node_) + ")");
  }
}

std::string YamlFields::where(const std::string& key) const {
  return "config " + file_ + ": " + (path_.empty() ? key : path_ + "." + key);
}

YAML::Node YamlFields::require(const std::string& key) {
  read_.insert(key);
  // Const lookup: a mutable operator[] would insert the key into the document.
  const YAML::Node& mapping = node_;
  YAML::Node value = mapping[key];
  if (!value.IsDefined() || value.IsNull()) throw std::invalid_argument(where(key) + " is missing");
  return value;
}

long long YamlFields::integer(const std::string& key, long long min, long long max) {
  const YAML::Node value = require(key);
  long long parsed = 0;
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, parsed)) {
    throw std::invalid_argument(where(key) + " must be an integer (got " + shown(value) + ")");
  }
  if (parsed < min || parsed > max) {
    throw std::invalid_argument(where(key) + " must be in [" + std::to_string(min) + ", " +
                                std::to_string(max) + "] (got " + std::to_string(parsed) + ")");
  }
  return parsed;
}

double YamlFields::number(const std::string& key, double min, double max) {
  const YAML::Node value = require(key);
  double parsed = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, parsed) ||
      !std::isfinite(parsed)) {
    throw std::invalid_argument(where(key) + " must be a finite number (got " + shown(value) + ")");
  }
  if (parsed < min || parsed > max) {
    throw std::invalid_argument(where(key) + " must be in [" + number_text(min) + ", " +
                                number_text(max) + "] (got " + number_text(parsed) + ")");
  }
  return parsed;
}

bool YamlFields::boolean(const std::string& key) {
  const YAML::Node value = require(key);
  bool parsed = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, parsed)) {
    throw std::invalid_argument(where(key) + " must be true or false (got " + shown(value) + ")");
  }
  return parsed;
}

std::string YamlFields::text(const std::string& key) {
  const YAML::Node value = require(key);
  if (!value.IsScalar()) {
    throw std::invalid_argument(where(key) + " must be text (got " + shown(value) + ")");
  }
  return value.Scalar();
}

std::vector<long long> YamlFields::integers(const std::string& key, long long min, long long max) {
  const YAML::Node value = require(key);
  if (!value.IsSequence() || value.size() == 0) {
    throw std::invalid_argument(where(key) + " must be a non-empty list of integers (got " +
                                shown(value) + ")");
  }
  std::vector<long long> parsed;
  for (const YAML::Node& item : value) {
    long long number = 0;
    if (!item.IsScalar() || !YAML::convert<long long>::decode(item, number) || number < min ||
        number > max) {
      throw std::invalid_argument(where(key) + " must be a list of integers in [" +
                                  std::to_string(min) + ", " + std::to_string(max) + "] (got " +
                                  shown(item) + " in the list)");
    }
    parsed.push_back(number);
  }
  return parsed;
}

bool YamlFields::has(const std::string& key) const {
  const YAML::Node& mapping = node_;
  const YAML::Node value = mapping[key];
  return value.IsDefined() && !value.IsNull();
}

YamlFields YamlFields::section(const std::string& key) {
  const YAML::Node value = require(key);
  if (!value.IsMap()) {
    throw std::invalid_argument(where(key) + " must be a mapping of fields (got " + shown(value) +
                                ")");
  }
  return YamlFields(value, file_, path_.empty() ? key : path_ + "." + key);
}

void YamlFields::reject_unknown() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!read_.count(key)) throw std::invalid_argument(where(key) + " is not a known field");
  }
}

}  // namespace distill_pipeline
