#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(ShapeOps, ReshapeInfersOneDimensionAndKeepsOrder) {
  const Tensor x = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 4, 5, 6});
  const Tensor y = nn_core::reshape(x, {3, -1});
  EXPECT_EQ(y.shape(), (Shape{3, 2}));
  EXPECT_EQ(y.to_vector(), x.to_vector());
  EXPECT_THROW(nn_core::reshape(x, {4, -1}), std::invalid_argument);
  EXPECT_EQ(nn_core::unsqueeze(x, 0).shape(), (Shape{1, 2, 3}));
  EXPECT_EQ(nn_core::unsqueeze(x, -1).shape(), (Shape{2, 3, 1}));
  EXPECT_EQ(nn_core::squeeze(nn_core::unsqueeze(x, 1), 1).shape(), (Shape{2, 3}));
  EXPECT_THROW(nn_core::squeeze(x, 0), std::invalid_argument);
}

TEST(ShapeOps, TransposeAndPermuteMoveValues) {
  const Tensor x = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(nn_core::transpose(x, 0, 1).to_vector(), (std::vector<float>{1, 4, 2, 5, 3, 6}));
  Generator g(1);
  const Tensor y = Tensor::randn(Shape{2, 3, 4, 5}, g);
  const Tensor p = nn_core::permute(y, {2, 0, 3, 1});
  EXPECT_EQ(p.shape(), (Shape{4, 2, 5, 3}));
  // p[c, a, d, b] == y[a, b, c, d]
  EXPECT_FLOAT_EQ(p.data()[((3 * 2 + 1) * 5 + 4) * 3 + 2], y.data()[((1 * 3 + 2) * 4 + 3) * 5 + 4]);
  EXPECT_THROW(nn_core::permute(y, {0, 0, 1, 2}), std::invalid_argument);
}

TEST(ShapeOps, SliceCatAndIndexSelectPickTheRightValues) {
  const Tensor x = Tensor::from_vector(Shape{3, 2}, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(nn_core::slice(x, 0, 1, 3).to_vector(), (std::vector<float>{3, 4, 5, 6}));
  EXPECT_EQ(nn_core::slice(x, 1, 1, 2).to_vector(), (std::vector<float>{2, 4, 6}));
  EXPECT_THROW(nn_core::slice(x, 0, 2, 4), std::invalid_argument);
  const Tensor c = nn_core::cat({x, nn_core::slice(x, 1, 0, 1)}, 1);
  EXPECT_EQ(c.shape(), (Shape{3, 3}));
  EXPECT_EQ(c.to_vector(), (std::vector<float>{1, 2, 1, 3, 4, 3, 5, 6, 5}));
  EXPECT_THROW(nn_core::cat({x, Tensor::zeros(Shape{2, 3})}, 0), std::invalid_argument);
  EXPECT_EQ(nn_core::index_select(x, {2, 0, 2}).to_vector(),
            (std::vector<float>{5, 6, 1, 2, 5, 6}));
  EXPECT_THROW(nn_core::index_select(x, {3}), std::invalid_argument);
}

TEST(ShapeOps, GradientsMatchFiniteDifferences) {
  Generator g(2);
  const Tensor x = random_input(Shape{2, 3, 4}, g);
  const Tensor y = random_input(Shape{2, 1, 4}, g);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::reshape(in[0], {4, 6}); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::transpose(in[0], 0, 2); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::permute(in[0], {1, 2, 0}); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::slice(in[0], 1, 1, 3); }, {x}));
  EXPECT_TRUE(gradcheck(
      [](const auto& in) {
        return nn_core::cat({in[0], in[1], in[0]}, 1);
      },
      {x, y}));
  EXPECT_TRUE(gradcheck(
      [](const auto& in) {
        return nn_core::index_select(in[0], {1, 1, 0});
      },
      {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::unsqueeze(in[0], 1); }, {x}));
}
