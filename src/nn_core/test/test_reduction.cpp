#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(Reduction, SumAndMeanOverAllElements) {
  const Tensor x = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 4, 5, 6});
  EXPECT_FLOAT_EQ(nn_core::sum(x).item(), 21.0f);
  EXPECT_FLOAT_EQ(nn_core::mean(x).item(), 3.5f);
  EXPECT_EQ(nn_core::sum(x).dim(), 0);
}

TEST(Reduction, SumAlongEachAxisWithAndWithoutKeepdim) {
  const Tensor x = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(nn_core::sum(x, 0).to_vector(), (std::vector<float>{5, 7, 9}));
  EXPECT_EQ(nn_core::sum(x, -1).to_vector(), (std::vector<float>{6, 15}));
  EXPECT_EQ(nn_core::sum(x, 1, true).shape(), (Shape{2, 1}));
  EXPECT_EQ(nn_core::mean(x, 0, true).shape(), (Shape{1, 3}));
  EXPECT_EQ(nn_core::mean(x, 1).to_vector(), (std::vector<float>{2, 5}));
}

TEST(Reduction, GradientsMatchFiniteDifferencesOnEveryAxis) {
  Generator g(9);
  const Tensor x = random_input(Shape{2, 3, 4, 2}, g);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::sum(in[0]); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::mean(in[0]); }, {x}));
  for (int axis = -4; axis < 4; ++axis) {
    EXPECT_TRUE(gradcheck([axis](const auto& in) { return nn_core::sum(in[0], axis); }, {x}))
        << axis;
    EXPECT_TRUE(gradcheck([axis](const auto& in) { return nn_core::mean(in[0], axis, true); }, {x}))
        << axis;
  }
}

TEST(Reduction, AxisOutOfRangeThrows) {
  const Tensor x = Tensor::zeros(Shape{2, 3});
  EXPECT_THROW(nn_core::sum(x, 2), std::invalid_argument);
  EXPECT_THROW(nn_core::mean(x, -3), std::invalid_argument);
}
