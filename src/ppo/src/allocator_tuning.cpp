#include "ppo/allocator_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ppo {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // trim the heap top only past 256 MiB free
  mallopt(M_TOP_PAD, 64 << 20);          // grow the heap in 64 MiB steps
  mallopt(M_MMAP_THRESHOLD, 32 << 20);   // serve blocks below 32 MiB (the maximum) from the heap
#endif
}

}  // namespace ppo
