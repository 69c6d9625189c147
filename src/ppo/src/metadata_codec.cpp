#include "metadata_codec.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace ppo::detail {

std::string encode_doubles(const std::vector<double>& values) {
  std::string text;
  char number[32];
  for (double value : values) {
    std::snprintf(number, sizeof number, "%.17g", value);
    text += (text.empty() ? "" : " ") + std::string(number);
  }
  return text;
}

std::string encode_integers(const std::vector<std::uint64_t>& values) {
  std::string text;
  for (std::uint64_t value : values) text += (text.empty() ? "" : " ") + std::to_string(value);
  return text;
}

const std::string& require_metadata(const nn_core::Metadata& metadata, const std::string& key,
                                    const std::string& source) {
  const auto found = metadata.find(key);
  if (found == metadata.end())
    throw std::invalid_argument(source + ": missing metadata " + key +
                                " (not a ppo checkpoint, or an incompatible one)");
  return found->second;
}

namespace {

template <typename T>
std::vector<T> decode(const nn_core::Metadata& metadata, const std::string& key,
                      const std::string& source) {
  std::istringstream in(require_metadata(metadata, key, source));
  std::vector<T> values;
  T value;
  while (in >> value) values.push_back(value);
  if (!in.eof())
    throw std::invalid_argument(source + ": metadata " + key + " is not a list of numbers");
  return values;
}

}  // namespace

std::vector<double> decode_doubles(const nn_core::Metadata& metadata, const std::string& key,
                                   const std::string& source) {
  return decode<double>(metadata, key, source);
}

std::vector<std::uint64_t> decode_integers(const nn_core::Metadata& metadata,
                                           const std::string& key, const std::string& source) {
  return decode<std::uint64_t>(metadata, key, source);
}

}  // namespace ppo::detail
