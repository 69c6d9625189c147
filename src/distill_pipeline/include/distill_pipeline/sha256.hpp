#pragma once
// SHA-256 (FIPS 180-4) of strings and files: the manifest's config hash and output checksums.
#include <filesystem>
#include <string>

namespace distill_pipeline {

/// Lower-case hex SHA-256 of `data`.
std::string sha256_hex(const std::string& data);

/// Lower-case hex SHA-256 of the file at `path`; throws std::runtime_error naming it if unreadable.
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace distill_pipeline
