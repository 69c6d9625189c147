#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "eval/parallel_for.hpp"

namespace {

TEST(ParallelFor, VisitsEveryItemExactlyOnceWithValidWorkerIds) {
  std::vector<std::atomic<int>> visits(1000);
  std::atomic<bool> bad_worker{false};
  eval::parallel_for(visits.size(), 3, [&](std::size_t item, int worker) {
    ++visits[item];
    if (worker < 0 || worker >= 3) bad_worker = true;
  });
  for (const auto& v : visits) EXPECT_EQ(v.load(), 1);
  EXPECT_FALSE(bad_worker);
}

TEST(ParallelFor, RethrowsTheFirstErrorAfterJoining) {
  EXPECT_THAT(
      [] {
        eval::parallel_for(100, 2, [](std::size_t item, int) {
          if (item == 17) throw std::runtime_error("episode 17 diverged");
        });
      },
      testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("episode 17")));
  EXPECT_THROW(eval::parallel_for(1, 0, [](std::size_t, int) {}), std::invalid_argument);
}

}  // namespace
