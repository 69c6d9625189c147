#include "tracked_pairs_broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>

#include <algorithm>

namespace assistive_sim {

TrackedPairsBroadphase::TrackedPairsBroadphase(int max_proxies)
    : btSimpleBroadphase(max_proxies),
      words_per_row_((static_cast<std::size_t>(max_proxies) + 63) / 64),
      cached_(static_cast<std::size_t>(max_proxies) * words_per_row_, 0) {}

void TrackedPairsBroadphase::set_cached(int i, int j, bool value) {
  std::uint64_t& word = cached_[row(i) + (j >> 6)];
  const std::uint64_t bit = std::uint64_t{1} << (j & 63);
  word = value ? (word | bit) : (word & ~bit);
}

namespace {

// btSimpleBroadphase::aabbOverlap, inlined (Bullet's lives in the shared library).
bool overlap(const btBroadphaseProxy& a, const btBroadphaseProxy& b) {
  return a.m_aabbMin[0] <= b.m_aabbMax[0] && b.m_aabbMin[0] <= a.m_aabbMax[0] &&
         a.m_aabbMin[1] <= b.m_aabbMax[1] && b.m_aabbMin[1] <= a.m_aabbMax[1] &&
         a.m_aabbMin[2] <= b.m_aabbMax[2] && b.m_aabbMin[2] <= a.m_aabbMax[2];
}

}  // namespace

// btSimpleBroadphase::calculateOverlappingPairs (Bullet 3.24) with findPair replaced by the bit.
// The pair cache is Bullet's hashed one, which removes pairs at once (no deferred removal).
void TrackedPairsBroadphase::calculateOverlappingPairs(btDispatcher* dispatcher) {
  if (m_numHandles < 0) return;
  int new_largest_index = -1;
  for (int i = 0; i <= m_LastHandleIndex; ++i) {
    btSimpleBroadphaseProxy* proxy0 = &m_pHandles[i];
    if (!proxy0->m_clientObject) continue;
    new_largest_index = i;
    for (int j = i + 1; j <= m_LastHandleIndex; ++j) {
      btSimpleBroadphaseProxy* proxy1 = &m_pHandles[j];
      if (!proxy1->m_clientObject) continue;
      if (overlap(*proxy0, *proxy1)) {
        // The cache refuses pairs its collision filter rejects: those stay unmarked.
        if (!cached(i, j) && m_pairCache->addOverlappingPair(proxy0, proxy1)) {
          set_cached(i, j, true);
        }
      } else if (cached(i, j)) {
        m_pairCache->removeOverlappingPair(proxy0, proxy1, dispatcher);
        set_cached(i, j, false);
      }
    }
  }
  m_LastHandleIndex = new_largest_index;
}

void TrackedPairsBroadphase::destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) {
  // btSimpleBroadphase removes every cached pair of the proxy and frees its handle.
  const int handle = static_cast<int>(static_cast<btSimpleBroadphaseProxy*>(proxy) - m_pHandles);
  for (int i = 0; i < handle; ++i) set_cached(i, handle, false);
  std::fill(cached_.begin() + static_cast<std::ptrdiff_t>(row(handle)),
            cached_.begin() + static_cast<std::ptrdiff_t>(row(handle + 1)), 0);
  btSimpleBroadphase::destroyProxy(proxy, dispatcher);
}

}  // namespace assistive_sim
