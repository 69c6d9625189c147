#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;
using nn_core::Tensor;

TEST(Autograd, ChainRuleThroughASharedSubexpression) {
  Tensor x = Tensor::from_vector(Shape{2}, {2.0f, 3.0f}).set_requires_grad(true);
  const Tensor y = x * x;              // used twice below
  nn_core::sum(y * x + y).backward();  // d/dx (x^3 + x^2) = 3x^2 + 2x
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{16.0f, 33.0f}));
}

TEST(Autograd, GradientsAccumulateAcrossBackwardCallsUntilZeroGrad) {
  Tensor x = Tensor::from_vector(Shape{1}, {1.5f}).set_requires_grad(true);
  nn_core::sum(x * 2.0f).backward();
  nn_core::sum(x * 3.0f).backward();
  EXPECT_FLOAT_EQ(x.grad().item(), 5.0f);
  x.zero_grad();
  EXPECT_FALSE(x.has_grad());
  EXPECT_EQ(x.grad_data(), nullptr);
}

TEST(Autograd, NoGradGuardRecordsNothingAndRestoresOnExit) {
  Tensor w = Tensor::ones(Shape{3}).set_requires_grad(true);
  {
    nn_core::NoGradGuard no_grad;
    EXPECT_FALSE(nn_core::grad_mode_enabled());
    const Tensor y = nn_core::exp(w) * 2.0f;
    EXPECT_FALSE(y.requires_grad());
    EXPECT_TRUE(y.is_leaf());
    { nn_core::NoGradGuard nested; }
    EXPECT_FALSE(nn_core::grad_mode_enabled());
  }
  EXPECT_TRUE(nn_core::grad_mode_enabled());
  EXPECT_TRUE((w * 2.0f).requires_grad());
}

TEST(Autograd, ConstantsReceiveNoGradient) {
  Tensor w = Tensor::ones(Shape{2}).set_requires_grad(true);
  const Tensor c = Tensor::full(Shape{2}, 4.0f);
  nn_core::sum(w * c).backward();
  EXPECT_FALSE(c.has_grad());
  EXPECT_EQ(w.grad().to_vector(), (std::vector<float>{4.0f, 4.0f}));
}

TEST(Autograd, DetachCutsTheGraph) {
  Tensor w = Tensor::full(Shape{1}, 2.0f).set_requires_grad(true);
  const Tensor y = w * w;
  nn_core::sum(y.detach() * w).backward();  // d/dw (const 4 * w) = 4
  EXPECT_FLOAT_EQ(w.grad().item(), 4.0f);
}

TEST(Autograd, BackwardNeedsAScalarThatRequiresGrad) {
  Tensor w = Tensor::ones(Shape{2}).set_requires_grad(true);
  EXPECT_THAT([&] { (w * 2.0f).backward(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("one-element tensor (got shape [2])")));
  EXPECT_THROW(Tensor::scalar(1.0f).backward(), std::logic_error);
}

TEST(Autograd, BackwardFreesTheGraph) {
  Tensor w = Tensor::ones(Shape{2}).set_requires_grad(true);
  const Tensor y = nn_core::sum(w * 3.0f);
  y.backward();
  EXPECT_TRUE(y.is_leaf());
}

TEST(Autograd, DeepChainsDoNotOverflowTheStack) {
  Tensor x = Tensor::ones(Shape{1}).set_requires_grad(true);
  Tensor y = x;
  for (int i = 0; i < 20000; ++i) y = y * 1.0f;
  nn_core::sum(y).backward();
  EXPECT_FLOAT_EQ(x.grad().item(), 1.0f);
}
