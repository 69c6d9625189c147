#pragma once
// Reading and writing safetensors files: an 8-byte little-endian header length, a JSON header
// {"name": {"dtype": "F32", "shape": [...], "data_offsets": [begin, end]}, "__metadata__": {...}},
// then the raw little-endian data. Readable by Python's safetensors or plain numpy + json.

#include <string>

#include "nn_core/state_dict.hpp"

namespace nn_core {

/// Largest header accepted on load (the Rust reference implementation's limit).
constexpr uint64_t kMaxSafetensorsHeaderBytes = 100'000'000;

/// Writes F32 tensors (sorted by name, packed without gaps, header padded to 8 bytes) to a
/// temporary file beside `path`, then renames it over `path`, so a crash never leaves a partial
/// file. Throws std::runtime_error if the file cannot be written, std::invalid_argument for an
/// undefined tensor or the reserved name "__metadata__".
void save_safetensors(const std::string& path, const StateDict& tensors,
                      const Metadata& metadata = {});
inline void save_safetensors(const std::string& path, const Checkpoint& checkpoint) {
  save_safetensors(path, checkpoint.tensors, checkpoint.metadata);
}

/// Reads and validates a whole file: header length within the file and the limit, JSON syntax,
/// dtype F32, shapes of rank <= 4, offsets inside the data buffer, matching the shape, not
/// overlapping and covering the buffer. Each failure throws std::invalid_argument that starts
/// with the path and says what was expected and what was found.
Checkpoint load_safetensors(const std::string& path);

}  // namespace nn_core
