#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../src/tracked_pairs_broadphase.hpp"

namespace assistive_sim {
namespace {

// The cached pairs as (handle, handle) in the cache's order.
std::vector<std::pair<int, int>> pairs_of(btSimpleBroadphase& broadphase,
                                          const std::vector<btBroadphaseProxy*>& proxies) {
  auto handle = [&proxies](const btBroadphaseProxy* proxy) {
    for (std::size_t p = 0; p < proxies.size(); ++p) {
      if (proxies[p] == proxy) return static_cast<int>(p);
    }
    return -1;
  };
  std::vector<std::pair<int, int>> out;
  btBroadphasePairArray& pairs = broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  for (int p = 0; p < pairs.size(); ++p) {
    out.emplace_back(handle(pairs[p].m_pProxy0), handle(pairs[p].m_pProxy1));
  }
  return out;
}

// Random boxes wander in and out of overlap, some in a filter group that rejects the others,
// and are now and then destroyed and created again in place (the new proxy takes the freed
// handle and overlaps the old one's partners): the cache must hold the same pairs in the
// same order as btSimpleBroadphase's, step after step.
TEST(TrackedPairsBroadphase, ChangesThePairCacheExactlyAsBtSimpleBroadphase) {
  constexpr int kBoxes = 40;
  btSimpleBroadphase reference(64);
  TrackedPairsBroadphase tracked(64);
  std::vector<int> owners(kBoxes);
  std::vector<btVector3> centres(kBoxes);
  std::vector<btBroadphaseProxy*> reference_proxies(kBoxes, nullptr),
      tracked_proxies(kBoxes, nullptr);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const btVector3 half(0.15, 0.15, 0.15);
  auto create = [&](int b) {
    const int group = b % 5 == 0 ? 2 : 1;  // group 2 collides only with group 1 ...
    const int mask = b % 5 == 0 ? 1 : 3;   // ... and group 1 with both
    for (auto* broadphase : {static_cast<btSimpleBroadphase*>(&reference),
                             static_cast<btSimpleBroadphase*>(&tracked)}) {
      btBroadphaseProxy* proxy = broadphase->createProxy(centres[b] - half, centres[b] + half, 0,
                                                         &owners[b], group, mask, nullptr);
      (broadphase == &reference ? reference_proxies : tracked_proxies)[b] = proxy;
    }
  };
  for (int b = 0; b < kBoxes; ++b) {
    centres[b] = btVector3(unit(random), unit(random), 0.3 * unit(random));
    create(b);
  }
  std::size_t most_pairs = 0;
  for (int step = 0; step < 300; ++step) {
    for (int b = 0; b < kBoxes; ++b) {
      if (step % 37 == 36 && b % 7 == step % 7) {
        reference.destroyProxy(reference_proxies[b], nullptr);
        tracked.destroyProxy(tracked_proxies[b], nullptr);
        create(b);
        continue;
      }
      centres[b] += btVector3(0.05 * unit(random), 0.05 * unit(random), 0.02 * unit(random));
      reference.setAabb(reference_proxies[b], centres[b] - half, centres[b] + half, nullptr);
      tracked.setAabb(tracked_proxies[b], centres[b] - half, centres[b] + half, nullptr);
    }
    reference.calculateOverlappingPairs(nullptr);
    tracked.calculateOverlappingPairs(nullptr);
    const auto expected = pairs_of(reference, reference_proxies);
    ASSERT_EQ(pairs_of(tracked, tracked_proxies), expected) << "step " << step;
    most_pairs = std::max(most_pairs, expected.size());
  }
  EXPECT_GT(most_pairs, 10u);  // the boxes did overlap
}

}  // namespace
}  // namespace assistive_sim
