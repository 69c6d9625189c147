#pragma once
// Whole files: writes that never leave a half-written file (write a temporary file in the same
// directory, flush it, then rename it over the target: atomic on POSIX file systems), and reads.
#include <filesystem>
#include <string>

namespace eval {

/// Writes `contents` to `path` atomically, creating parent directories.
/// Throws std::runtime_error naming the path if any step fails (the target is then untouched).
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

/// The contents of `path`, byte for byte.
/// Throws std::invalid_argument "cannot read PATH" if it cannot be opened or read.
std::string read_whole_file(const std::filesystem::path& path);

/// A temporary sibling of `path` for writers that produce the file themselves (HDF5, safetensors);
/// publish it with std::filesystem::rename(temporary, path).
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

}  // namespace eval
