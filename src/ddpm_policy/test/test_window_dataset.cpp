#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ddpm_policy/window_dataset.hpp"

namespace ddpm_policy {
namespace {

/// A trajectory whose observation k is (base + k) and action k is -(base + k), one feature each.
Trajectory ramp(int length, float base) {
  Trajectory trajectory;
  trajectory.observations.resize(length, 1);
  trajectory.actions.resize(length, 1);
  for (int k = 0; k < length; ++k) {
    trajectory.observations(k, 0) = base + k;
    trajectory.actions(k, 0) = -(base + k);
  }
  return trajectory;
}

TEST(WindowDataset, CountsWindowsLikeDiffusionPolicysSampler) {
  // DP create_indices: starts from -pad_before to L - horizon + pad_after.
  const WindowShape shape{2, 16, 1, 7};
  const WindowDataset dataset({ramp(200, 0), ramp(30, 1000)}, shape);
  EXPECT_EQ(dataset.size(), (200 - 16 + 7 + 1 + 1) + (30 - 16 + 7 + 1 + 1));
  EXPECT_EQ(dataset.windows().front().start, -1);
  EXPECT_EQ(dataset.windows()[192].start, 191);
  EXPECT_EQ(dataset.windows()[193].trajectory, 1);
}

TEST(WindowDataset, PadsByRepeatingTheFirstAndLastFrames) {
  const WindowShape shape{2, 4, 1, 2};
  const WindowDataset dataset({ramp(5, 10)}, shape);
  ASSERT_EQ(dataset.size(), 5);  // starts -1, 0, 1, 2, 3
  RowMatrix obs;
  RowMatrix actions;
  dataset.gather({0, 4, 2}, obs, actions);
  ASSERT_EQ(obs.rows(), 6);
  ASSERT_EQ(actions.rows(), 12);
  const float expected_obs[] = {10, 10, 13, 14, 11, 12};
  const float expected_actions[] = {-10, -10, -11, -12, -13, -14, -14, -14, -11, -12, -13, -14};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(obs(i, 0), expected_obs[i]) << i;
  for (int i = 0; i < 12; ++i) EXPECT_EQ(actions(i, 0), expected_actions[i]) << i;
}

TEST(WindowDataset, ShortEpisodesStillYieldPaddedWindows) {
  const WindowDataset dataset({ramp(1, 3)}, WindowShape{2, 16, 1, 15});
  EXPECT_EQ(dataset.size(), 2);
  RowMatrix obs;
  RowMatrix actions;
  dataset.gather({1}, obs, actions);
  EXPECT_TRUE((actions.array() == -3.0f).all());
}

TEST(WindowDataset, RejectsInconsistentTrajectoriesAndEmptyResults) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  Trajectory broken = ramp(5, 0);
  broken.actions.conservativeResize(4, 1);
  EXPECT_THAT(
      [&] {
        WindowDataset({ramp(5, 0), broken}, WindowShape{2, 4, 1, 2});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("trajectory 1 has 5 observations but 4 actions")));
  EXPECT_THAT(
      [] {
        WindowDataset({ramp(3, 0)}, WindowShape{2, 16, 1, 7});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("no trajectory is long enough")));
  const WindowDataset dataset({ramp(5, 0)}, WindowShape{2, 4, 1, 2});
  RowMatrix obs;
  RowMatrix actions;
  EXPECT_THROW(dataset.gather({5}, obs, actions), std::invalid_argument);
}

}  // namespace
}  // namespace ddpm_policy
