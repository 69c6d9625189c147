#pragma once
// Bullet's all-pairs broadphase (btSimpleBroadphase) that remembers which pairs it has put in the
// overlapping-pair cache. btSimpleBroadphase looks every one of its n (n - 1) / 2 pairs up in the
// cache's hash table on every step, overlapping or not (about 10 % of a Drinking step, with its
// 64 particles); this one tests a bit instead. It makes the same changes to the cache in the same
// order, so the simulation is the same bit for bit.
#include <BulletCollision/BroadphaseCollision/btSimpleBroadphase.h>

#include <cstdint>
#include <vector>

namespace assistive_sim {

class TrackedPairsBroadphase final : public btSimpleBroadphase {
 public:
  explicit TrackedPairsBroadphase(int max_proxies);

  void calculateOverlappingPairs(btDispatcher* dispatcher) override;
  void destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override;

 private:
  // Whether the cache holds the pair of handles i < j.
  bool cached(int i, int j) const { return (cached_[row(i) + (j >> 6)] >> (j & 63)) & 1u; }
  void set_cached(int i, int j, bool value);
  std::size_t row(int i) const { return static_cast<std::size_t>(i) * words_per_row_; }

  std::size_t words_per_row_;
  std::vector<std::uint64_t> cached_;  // bit j of row i, for i < j
};

}  // namespace assistive_sim
