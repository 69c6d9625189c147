#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "ppo/thread_pool.hpp"

TEST(ThreadPool, RunsEveryItemOnceForManyLoops) {
  ppo::ThreadPool pool(3);
  for (int loop = 0; loop < 200; ++loop) {
    std::vector<int> hits(17, 0);
    pool.parallel_for(hits.size(), [&](std::size_t i) { hits[i] += 1; });
    for (int h : hits) ASSERT_EQ(h, 1);
  }
}

TEST(ThreadPool, RethrowsATaskException) {
  ppo::ThreadPool pool(2);
  EXPECT_THROW(pool.parallel_for(8,
                                 [](std::size_t i) {
                                   if (i == 5) throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  std::atomic<int> count{0};
  pool.parallel_for(8, [&](std::size_t) { ++count; });
  EXPECT_EQ(count.load(), 8);
}

TEST(ThreadPool, SingleThreadRunsInline) {
  ppo::ThreadPool pool(1);
  EXPECT_EQ(pool.num_threads(), 1u);
  int sum = 0;
  pool.parallel_for(4, [&](std::size_t i) { sum += static_cast<int>(i); });
  EXPECT_EQ(sum, 6);
}
