#include "nn_core/buffer.hpp"

#include <unordered_map>
#include <vector>

namespace nn_core::detail {

namespace {

constexpr std::align_val_t kAlignment{64};
constexpr std::size_t kPooledMinBytes = 4096;      // smaller blocks: malloc is fast enough
constexpr std::size_t kPoolMaxBytes = 512u << 20;  // cached bytes per thread

/// Free blocks by exact size class (bytes rounded up to 64). One per thread, so no locking; a
/// block released on another thread simply joins that thread's pool.
class BufferPool {
 public:
  ~BufferPool() {
    for (auto& [bytes, blocks] : free_) {
      for (void* block : blocks) ::operator delete(block, kAlignment);
    }
  }
  void* acquire(std::size_t bytes) {
    auto it = free_.find(bytes);
    if (it != free_.end() && !it->second.empty()) {
      void* block = it->second.back();
      it->second.pop_back();
      cached_ -= bytes;
      return block;
    }
    return ::operator new(bytes, kAlignment);
  }
  void release(void* block, std::size_t bytes) noexcept {
    if (cached_ + bytes > kPoolMaxBytes) {
      ::operator delete(block, kAlignment);
      return;
    }
    try {
      free_[bytes].push_back(block);
      cached_ += bytes;
    } catch (...) {
      ::operator delete(block, kAlignment);
    }
  }

 private:
  std::unordered_map<std::size_t, std::vector<void*>> free_;
  std::size_t cached_ = 0;
};

BufferPool& pool() {
  thread_local BufferPool instance;
  return instance;
}

std::size_t size_class(std::size_t bytes) {
  return (bytes + 63) & ~std::size_t{63};
}

}  // namespace

void* acquire_buffer(std::size_t bytes) {
  if (bytes < kPooledMinBytes) return ::operator new(bytes, kAlignment);
  return pool().acquire(size_class(bytes));
}

void release_buffer(void* block, std::size_t bytes) noexcept {
  if (block == nullptr) return;
  if (bytes < kPooledMinBytes) {
    ::operator delete(block, kAlignment);
    return;
  }
  pool().release(block, size_class(bytes));
}

}  // namespace nn_core::detail
