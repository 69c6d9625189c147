#include "nn_core/safetensors.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "nn_core's safetensors I/O copies raw floats and needs a little-endian host"
#endif

namespace nn_core {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument("safetensors " + path + ": " + what);
}

void write_all(int fd, const char* bytes, size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t written = ::write(fd, bytes, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("safetensors " + path + ": write failed: " + std::strerror(errno));
    }
    bytes += written;
    size -= static_cast<size_t>(written);
  }
}

struct Entry {
  std::string name;
  uint64_t begin;
  uint64_t end;
};

uint64_t as_u64(const json& value, const std::string& path, const std::string& what) {
  if (!value.is_number_unsigned())
    fail(path, what + " must be a non-negative integer, got " + value.dump());
  return value.get<uint64_t>();
}

}  // namespace

void save_safetensors(const std::string& path, const StateDict& tensors, const Metadata& metadata) {
  json header = json::object();
  uint64_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    if (name == "__metadata__") {
      throw std::invalid_argument("save_safetensors " + path +
                                  ": '__metadata__' is reserved and cannot name a tensor");
    }
    if (!tensor.defined()) {
      throw std::invalid_argument("save_safetensors " + path + ": tensor '" + name +
                                  "' is undefined");
    }
    const uint64_t bytes = sizeof(float) * static_cast<uint64_t>(tensor.numel());
    header[name] = {{"dtype", "F32"},
                    {"shape", tensor.shape().to_vector()},
                    {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  if (!metadata.empty()) header["__metadata__"] = metadata;
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');
  const uint64_t length = text.size();

  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    throw std::runtime_error("safetensors " + path + ": cannot create " + temporary + ": " +
                             std::strerror(errno));
  }
  try {
    char length_bytes[8];
    std::memcpy(length_bytes, &length, 8);
    write_all(fd, length_bytes, 8, path);
    write_all(fd, text.data(), text.size(), path);
    for (const auto& [name, tensor] : tensors) {
      write_all(fd, reinterpret_cast<const char*>(tensor.data()),
                sizeof(float) * static_cast<size_t>(tensor.numel()), path);
    }
    if (::fsync(fd) != 0) {
      throw std::runtime_error("safetensors " + path + ": fsync failed: " + std::strerror(errno));
    }
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (::close(fd) != 0 || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    throw std::runtime_error("safetensors " + path + ": cannot finish writing: " + reason);
  }
}

Checkpoint load_safetensors(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open file");
  const std::vector<char> file((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  if (file.size() < 8) {
    fail(path, "truncated: " + std::to_string(file.size()) +
                   " bytes, shorter than the 8-byte header length");
  }
  uint64_t length = 0;
  std::memcpy(&length, file.data(), 8);
  if (length > kMaxSafetensorsHeaderBytes) {
    fail(path, "header length " + std::to_string(length) + " exceeds the limit of " +
                   std::to_string(kMaxSafetensorsHeaderBytes) + " bytes");
  }
  if (length > file.size() - 8) {
    fail(path, "truncated: header length " + std::to_string(length) + " exceeds the " +
                   std::to_string(file.size() - 8) + " bytes after the length field");
  }
  json header;
  try {
    header = json::parse(file.begin() + 8, file.begin() + 8 + static_cast<std::ptrdiff_t>(length));
  } catch (const json::parse_error& e) {
    fail(path, std::string("header is not valid JSON: ") + e.what());
  }
  if (!header.is_object())
    fail(path, "header must be a JSON object, got " + std::string(header.type_name()));

  const char* data = file.data() + 8 + length;
  const uint64_t data_size = file.size() - 8 - length;
  Checkpoint checkpoint;
  std::vector<Entry> entries;
  for (const auto& [name, info] : header.items()) {
    if (name == "__metadata__") {
      if (!info.is_object()) fail(path, "__metadata__ must be an object of strings");
      for (const auto& [key, value] : info.items()) {
        if (!value.is_string()) {
          fail(path, "__metadata__ '" + key + "' must be a string, got " + value.dump());
        }
        checkpoint.metadata[key] = value.get<std::string>();
      }
      continue;
    }
    const std::string where = "tensor '" + name + "'";
    if (!info.is_object()) fail(path, where + " must be an object, got " + info.dump());
    for (const char* field : {"dtype", "shape", "data_offsets"}) {
      if (!info.contains(field)) fail(path, where + ": missing field '" + field + "'");
    }
    const json& dtype = info["dtype"];
    if (!dtype.is_string() || dtype.get<std::string>() != "F32") {
      fail(path, where + ": dtype must be \"F32\", got " + dtype.dump());
    }
    const json& shape_json = info["shape"];
    if (!shape_json.is_array() || shape_json.size() > static_cast<size_t>(Shape::kMaxRank)) {
      fail(path, where + ": shape must be an array of at most " + std::to_string(Shape::kMaxRank) +
                     " sizes, got " + shape_json.dump());
    }
    std::vector<int64_t> dims;
    uint64_t numel = 1;
    for (const json& d : shape_json) {
      const uint64_t size = as_u64(d, path, where + ": shape entry");
      if (size > (uint64_t{1} << 40)) fail(path, where + ": shape entry too large: " + d.dump());
      dims.push_back(static_cast<int64_t>(size));
      numel *= size;
    }
    const json& offsets = info["data_offsets"];
    if (!offsets.is_array() || offsets.size() != 2) {
      fail(path, where + ": data_offsets must be [begin, end], got " + offsets.dump());
    }
    const uint64_t begin = as_u64(offsets[0], path, where + ": data_offsets begin");
    const uint64_t end = as_u64(offsets[1], path, where + ": data_offsets end");
    if (begin > end) {
      fail(path, where + ": data_offsets begin " + std::to_string(begin) + " > end " +
                     std::to_string(end));
    }
    if (end - begin != numel * sizeof(float)) {
      fail(path, where + ": data_offsets span " + std::to_string(end - begin) + " bytes, shape " +
                     shape_json.dump() + " of F32 needs " + std::to_string(numel * sizeof(float)));
    }
    if (end > data_size) {
      fail(path, where + ": data_offsets end " + std::to_string(end) + " lies beyond the " +
                     std::to_string(data_size) + "-byte data buffer (truncated file?)");
    }
    Tensor tensor = Tensor::empty(Shape(dims));
    if (end > begin) std::memcpy(tensor.data(), data + begin, end - begin);
    checkpoint.tensors.emplace(name, tensor);
    entries.push_back(Entry{name, begin, end});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.begin < b.begin || (a.begin == b.begin && a.end < b.end);
  });
  uint64_t covered = 0;
  for (size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].begin < covered) {
      fail(path, "tensors '" + entries[i - 1].name + "' and '" + entries[i].name +
                     "' overlap in the data buffer");
    }
    if (entries[i].begin > covered) {
      fail(path, "data buffer bytes [" + std::to_string(covered) + ", " +
                     std::to_string(entries[i].begin) + ") belong to no tensor");
    }
    covered = entries[i].end;
  }
  if (covered != data_size) {
    fail(path, "data buffer has " + std::to_string(data_size) + " bytes but the tensors cover " +
                   std::to_string(covered));
  }
  return checkpoint;
}

}  // namespace nn_core
