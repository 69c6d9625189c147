#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;

namespace {
/// Max |(M M^T or M^T M) / gain^2 - I| over the smaller Gram matrix of a (rows, cols) tensor.
double orthogonality_error(const Tensor& t, float gain) {
  const int64_t rows = t.size(0);
  const int64_t cols = t.numel() / rows;
  const bool by_rows = rows <= cols;
  const int64_t n = by_rows ? rows : cols;
  const int64_t len = by_rows ? cols : rows;
  double worst = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t j = 0; j < n; ++j) {
      double dot = 0.0;
      for (int64_t k = 0; k < len; ++k) {
        const double a = by_rows ? t.data()[i * cols + k] : t.data()[k * cols + i];
        const double b = by_rows ? t.data()[j * cols + k] : t.data()[k * cols + j];
        dot += a * b;
      }
      worst = std::max(worst, std::abs(dot / (gain * gain) - (i == j ? 1.0 : 0.0)));
    }
  }
  return worst;
}
}  // namespace

TEST(Init, OrthogonalGivesOrthonormalRowsOrColumnsTimesGain) {
  Generator g(1);
  for (Shape shape : {Shape{64, 25}, Shape{7, 64}, Shape{16, 16}, Shape{4, 2, 3}}) {
    Tensor t = Tensor::empty(shape);
    nn_core::init::orthogonal_(t, std::sqrt(2.0f), g);
    EXPECT_LT(orthogonality_error(t, std::sqrt(2.0f)), 1e-5) << shape.str();
  }
  Tensor vector = Tensor::empty(Shape{3});
  EXPECT_THROW(nn_core::init::orthogonal_(vector, 1.0f, g), std::invalid_argument);
}

TEST(Init, SameSeedGivesSameValues) {
  Tensor a = Tensor::empty(Shape{8, 5});
  Tensor b = Tensor::empty(Shape{8, 5});
  Generator ga(9), gb(9);
  nn_core::init::orthogonal_(a, 0.01f, ga);
  nn_core::init::orthogonal_(b, 0.01f, gb);
  EXPECT_EQ(a.to_vector(), b.to_vector());
}

TEST(Init, NormalUniformAndConstantsHaveTheRequestedValues) {
  Generator g(2);
  Tensor t = Tensor::empty(Shape{200, 100});
  nn_core::init::normal_(t, 0.0f, 0.02f, g);
  double s = 0, s2 = 0;
  for (float v : t.to_vector()) {
    s += v;
    s2 += double(v) * v;
  }
  EXPECT_NEAR(s / t.numel(), 0.0, 5e-4);
  EXPECT_NEAR(std::sqrt(s2 / t.numel()), 0.02, 5e-4);
  nn_core::init::uniform_(t, -0.5f, 0.25f, g);
  for (float v : t.to_vector()) {
    ASSERT_GE(v, -0.5f);
    ASSERT_LT(v, 0.25f);
  }
  nn_core::init::zeros_(t);
  EXPECT_EQ(nn_core::sum(t).item(), 0.0f);
  nn_core::init::ones_(t);
  EXPECT_EQ(nn_core::sum(t).item(), 20000.0f);
}
