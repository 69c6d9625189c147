#pragma once
// Exact text encoding of numbers for safetensors metadata (which holds only strings): float64 in
// 17 significant digits round-trips bit for bit.
#include <cstdint>
#include <nn_core/state_dict.hpp>
#include <string>
#include <vector>

namespace ppo::detail {

std::string encode_doubles(const std::vector<double>& values);
std::string encode_integers(const std::vector<std::uint64_t>& values);

/// The metadata value at key; throws std::invalid_argument "<source>: missing metadata <key>".
const std::string& require_metadata(const nn_core::Metadata& metadata, const std::string& key,
                                    const std::string& source);
std::vector<double> decode_doubles(const nn_core::Metadata& metadata, const std::string& key,
                                   const std::string& source);
std::vector<std::uint64_t> decode_integers(const nn_core::Metadata& metadata,
                                           const std::string& key, const std::string& source);

}  // namespace ppo::detail
