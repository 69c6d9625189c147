#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;

TEST(Shape, CountsElementsAndPrints) {
  const Shape s{2, 3, 4};
  EXPECT_EQ(s.rank(), 3);
  EXPECT_EQ(s.numel(), 24);
  EXPECT_EQ(s.str(), "[2, 3, 4]");
  EXPECT_EQ(Shape{}.numel(), 1);
  EXPECT_EQ(s.outer(1), 2);
  EXPECT_EQ(s.inner(1), 4);
  EXPECT_EQ(s.normalize_axis(-1), 2);
  EXPECT_EQ(s.without(1), (Shape{2, 4}));
  EXPECT_EQ(s.with(-1, 7), (Shape{2, 3, 7}));
}

TEST(Shape, RejectsTooManyOrNegativeDimensions) {
  EXPECT_THAT(
      [] {
        Shape({1, 2, 3, 4, 5});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("at most 4 dimensions")));
  EXPECT_THAT(
      [] {
        Shape({2, -1});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("must be >= 0, got -1")));
  EXPECT_THROW(Shape({2, 3}).normalize_axis(2), std::invalid_argument);
}

TEST(Shape, BroadcastShapeAlignsFromTheRight) {
  EXPECT_EQ(nn_core::broadcast_shape(Shape{5, 1, 3}, Shape{4, 1}, "t"), (Shape{5, 4, 3}));
  EXPECT_EQ(nn_core::broadcast_shape(Shape{}, Shape{2}, "t"), (Shape{2}));
  EXPECT_THROW(nn_core::broadcast_shape(Shape{2}, Shape{3}, "t"), std::invalid_argument);
}
