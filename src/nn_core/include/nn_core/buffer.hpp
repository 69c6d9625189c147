#pragma once
// Float storage for tensors: 64-byte aligned for AVX-512, left uninitialised on resize (an op that
// overwrites its output does not first pay for zero-filling it), and recycled through a
// per-thread pool so a training loop that allocates the same sizes every step stops calling
// malloc (glibc maps and unmaps blocks of 128 KiB and more each time, with page faults).

#include <cstddef>
#include <new>
#include <vector>

namespace nn_core {

namespace detail {
/// A 64-byte aligned block of at least `bytes`, reused from this thread's pool when one of the
/// same size class is free.
void* acquire_buffer(std::size_t bytes);
/// Returns a block from acquire_buffer(bytes) to this thread's pool (or frees it when the pool is
/// full).
void release_buffer(void* block, std::size_t bytes) noexcept;
}  // namespace detail

/// Allocator that aligns to 64 bytes and default-initialises (does not zero) new elements.
template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}

  T* allocate(std::size_t n) { return static_cast<T*>(detail::acquire_buffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { detail::release_buffer(p, n * sizeof(T)); }
  template <class U>
  void construct(U* p) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U>;
  };
  bool operator==(const AlignedAllocator&) const { return true; }
  bool operator!=(const AlignedAllocator&) const { return false; }
};

using FloatBuffer = std::vector<float, AlignedAllocator<float>>;

}  // namespace nn_core
