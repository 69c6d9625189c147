#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(Dropout, ZeroesAboutPAndScalesTheRest) {
  Generator g(1);
  const Tensor x = Tensor::ones(Shape{100, 100});
  const Tensor y = nn_core::dropout(x, 0.3f, true, g);
  int zeros = 0;
  for (float v : y.to_vector()) {
    if (v == 0.0f) {
      ++zeros;
    } else {
      EXPECT_FLOAT_EQ(v, 1.0f / 0.7f);
    }
  }
  EXPECT_NEAR(zeros / 10000.0, 0.3, 0.02);
}

TEST(Dropout, IsTheIdentityInEvalModeOrAtZeroAndRejectsBadP) {
  Generator g(2);
  const Tensor x = Tensor::randn(Shape{4}, g);
  EXPECT_EQ(nn_core::dropout(x, 0.5f, false, g).impl(), x.impl());
  EXPECT_EQ(nn_core::dropout(x, 0.0f, true, g).impl(), x.impl());
  EXPECT_THROW(nn_core::dropout(x, 1.0f, true, g), std::invalid_argument);
  nn_core::Dropout module(0.5f, 7);
  module.eval();
  EXPECT_EQ(module.forward(x).impl(), x.impl());
}

TEST(Dropout, SameSeedGivesSameMaskAndGradientMatchesFiniteDifferences) {
  nn_core::Dropout a(0.4f, 9), b(0.4f, 9);
  const Tensor x = Tensor::ones(Shape{64});
  EXPECT_EQ(a.forward(x).to_vector(), b.forward(x).to_vector());
  Generator g(3);
  const Tensor input = random_input(Shape{5, 4}, g);
  EXPECT_TRUE(gradcheck(
      [](const auto& in) {
        Generator fixed(11);  // the same mask on every evaluation
        return nn_core::dropout(in[0], 0.4f, true, fixed);
      },
      {input}));
}
