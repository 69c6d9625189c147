#include "eval/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace eval {

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  // A directory opens as a stream that reads nothing.
  std::error_code ignored;
  if (!in || std::filesystem::is_directory(path, ignored)) {
    throw std::invalid_argument("cannot read " + path.string());
  }
  std::stringstream contents;
  contents << in.rdbuf();  // an empty file sets failbit on `contents` only
  if (in.bad()) throw std::invalid_argument("cannot read " + path.string());
  return contents.str();
}

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  // pid and a process-wide counter keep concurrent writers (processes and threads) apart.
  static std::atomic<unsigned> counter{0};
  return path.parent_path() / ("." + path.filename().string() + ".tmp." +
                               std::to_string(::getpid()) + "." + std::to_string(counter++));
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path temporary = temporary_sibling(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    const std::string reason = error.message();
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                             reason);
  }
}

}  // namespace eval
