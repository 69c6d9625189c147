#include <gtest/gtest.h>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;
using nn_core::Tensor;

TEST(ClipGradNorm, ScalesAllGradientsByTheGlobalNorm) {
  Tensor a = Tensor::zeros(Shape{1}).set_requires_grad(true);
  Tensor b = Tensor::zeros(Shape{1}).set_requires_grad(true);
  Tensor unused = Tensor::zeros(Shape{3}).set_requires_grad(true);
  nn_core::sum(a * 3.0f + b * 4.0f).backward();
  const double norm = nn_core::clip_grad_norm_({a, b, unused}, 0.5);
  EXPECT_DOUBLE_EQ(norm, 5.0);
  const double scale = 0.5 / (5.0 + 1e-6);
  EXPECT_FLOAT_EQ(a.grad().item(), static_cast<float>(3.0 * scale));
  EXPECT_FLOAT_EQ(b.grad().item(), static_cast<float>(4.0 * scale));
  EXPECT_FALSE(unused.has_grad());
}

TEST(ClipGradNorm, LeavesSmallGradientsAloneAndRejectsNonPositiveMax) {
  Tensor a = Tensor::zeros(Shape{2}).set_requires_grad(true);
  nn_core::sum(a * 0.1f).backward();
  nn_core::clip_grad_norm_({a}, 1.0);
  EXPECT_FLOAT_EQ(a.grad().to_vector()[0], 0.1f);
  EXPECT_THROW(nn_core::clip_grad_norm_({a}, 0.0), std::invalid_argument);
}
