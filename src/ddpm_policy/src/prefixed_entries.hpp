#pragma once
// Name-prefixed groups of checkpoint entries ("model.", "optimizer.", ...) and the counters stored
// as metadata (private to the package).
#include <stdexcept>
#include <string>

#include "nn_core/state_dict.hpp"

namespace ddpm_policy::detail {

/// Copies every entry of `from` into `into` with `prefix` put before its name.
template <class Map>
void put_prefixed(const std::string& prefix, const Map& from, Map& into) {
  for (const auto& entry : from) into[prefix + entry.first] = entry.second;
}

/// The entries of `from` whose names start with `prefix`, with the prefix removed.
template <class Map>
Map take_prefixed(const std::string& prefix, const Map& from) {
  Map taken;
  for (const auto& entry : from) {
    if (entry.first.compare(0, prefix.size(), prefix) == 0) {
      taken[entry.first.substr(prefix.size())] = entry.second;
    }
  }
  return taken;
}

/// The non-negative integer stored as metadata `key`; throws std::invalid_argument starting with
/// `path` if it is missing or malformed.
template <class Integer>
Integer read_counter(const nn_core::Metadata& metadata, const std::string& key,
                     const std::string& path) {
  const auto found = metadata.find(key);
  if (found == metadata.end()) throw std::invalid_argument(path + ": missing metadata " + key);
  try {
    std::size_t used = 0;
    const long long value = std::stoll(found->second, &used);
    if (used == found->second.size() && value >= 0) return static_cast<Integer>(value);
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(path + ": metadata " + key +
                              " must be a non-negative integer (got '" + found->second + "')");
}

}  // namespace ddpm_policy::detail
