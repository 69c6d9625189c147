#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(Softmax, RowsSumToOneAndMatchTheFormula) {
  const Tensor x = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 1000, 1000, 1000});
  const Tensor y = nn_core::softmax(x);
  const double z = std::exp(1.0) + std::exp(2.0) + std::exp(3.0);
  EXPECT_NEAR(y.data()[0], std::exp(1.0) / z, 1e-6);
  EXPECT_NEAR(y.data()[2], std::exp(3.0) / z, 1e-6);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(y.data()[i], 1.0 / 3.0, 1e-6);
}

TEST(Softmax, MaskedEntriesGetZeroWeightAndFullyMaskedRowsAreZero) {
  const Tensor x = Tensor::from_vector(Shape{2, 2, 2}, {1, 5, 2, 3, 4, 4, 0, 9});
  const Tensor mask = Tensor::from_vector(Shape{2, 2}, {0, 1, 1, 1});
  const Tensor y = nn_core::masked_softmax(x, mask);
  EXPECT_EQ(y.to_vector(), (std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0}));
  EXPECT_THAT(
      [&] { nn_core::masked_softmax(x, Tensor::zeros(Shape{3})); },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("trailing dimensions")));
}

TEST(Softmax, GradientsMatchFiniteDifferencesWithAndWithoutMask) {
  Generator g(1);
  const Tensor x = random_input(Shape{2, 3, 4, 5}, g);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::softmax(in[0]); }, {x}));
  const Tensor mask = nn_core::slice(nn_core::causal_mask(5), 0, 1, 5);  // (4, 5)
  EXPECT_TRUE(gradcheck([&](const auto& in) { return nn_core::masked_softmax(in[0], mask); }, {x}));
  const Tensor additive = Tensor::randn(Shape{5}, g);
  EXPECT_TRUE(gradcheck([&](const auto& in) { return nn_core::softmax(in[0] + additive); }, {x}));
}
