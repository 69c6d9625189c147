#include <gtest/gtest.h>

#include <cmath>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;
using nn_core::testing::random_input_away_from;

namespace {
using UnaryFn = Tensor (*)(const Tensor&);

/// Values equal to `reference` element-wise, and the gradient matches finite differences.
void check_unary(UnaryFn fn, double (*reference)(double), Tensor x, float tolerance = 1e-5f) {
  const Tensor y = fn(x);
  ASSERT_EQ(y.shape(), x.shape());
  for (int64_t i = 0; i < x.numel(); ++i) {
    const double expected = reference(x.data()[i]);
    EXPECT_NEAR(y.data()[i], expected, tolerance * (1.0 + std::abs(expected)))
        << "x=" << x.data()[i];
  }
  EXPECT_TRUE(gradcheck([fn](const auto& in) { return fn(in[0]); }, {x}));
}

double relu_ref(double x) {
  return x > 0 ? x : 0;
}
double sigmoid_ref(double x) {
  return 1 / (1 + std::exp(-x));
}
double silu_ref(double x) {
  return x * sigmoid_ref(x);
}
double gelu_ref(double x) {
  return 0.5 * x * (1 + std::erf(x / std::sqrt(2.0)));
}
double softplus_ref(double x) {
  return x > 20 ? x : std::log1p(std::exp(x));
}
double mish_ref(double x) {
  return x * std::tanh(softplus_ref(x));
}
double square_ref(double x) {
  return x * x;
}
double exp_ref(double x) {
  return std::exp(x);
}
double log_ref(double x) {
  return std::log(x);
}
double sqrt_ref(double x) {
  return std::sqrt(x);
}
double abs_ref(double x) {
  return std::abs(x);
}
double tanh_ref(double x) {
  return std::tanh(x);
}

Tensor positive_input(const Shape& shape, Generator& g) {
  Tensor x = random_input(shape, g);
  for (int64_t i = 0; i < x.numel(); ++i) x.data()[i] = 0.3f + std::abs(x.data()[i]);
  return x;
}
}  // namespace

TEST(Elementwise, ExpLogSqrtMatchTheStandardLibraryAndDifferentiate) {
  Generator g(1);
  check_unary(nn_core::exp, exp_ref, random_input(Shape{3, 5}, g));
  check_unary(nn_core::log, log_ref, positive_input(Shape{4, 2}, g));
  check_unary(nn_core::sqrt, sqrt_ref, positive_input(Shape{2, 3, 2}, g));
  check_unary(nn_core::square, square_ref, random_input(Shape{7}, g));
  check_unary(nn_core::abs, abs_ref, random_input_away_from(Shape{6}, g, {0.0f}));
}

TEST(Elementwise, PowMatchesStdPowAndDifferentiates) {
  Generator g(2);
  const Tensor x = positive_input(Shape{3, 3}, g);
  const Tensor y = nn_core::pow(x, 1.5f);
  for (int64_t i = 0; i < x.numel(); ++i)
    EXPECT_NEAR(y.data()[i], std::pow(x.data()[i], 1.5f), 1e-5);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::pow(in[0], 1.5f); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::pow(in[0], -0.5f); }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::pow(in[0], 2.0f); }, {x}));
}

TEST(Elementwise, ClampLimitsValuesAndPassesGradientOnlyInside) {
  Generator g(3);
  const Tensor x = random_input_away_from(Shape{5, 4}, g, {-0.5f, 0.5f});
  const Tensor y = nn_core::clamp(x, -0.5f, 0.5f);
  for (int64_t i = 0; i < x.numel(); ++i) {
    EXPECT_FLOAT_EQ(y.data()[i], std::min(0.5f, std::max(-0.5f, x.data()[i])));
  }
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::clamp(in[0], -0.5f, 0.5f); }, {x}));
}

TEST(Elementwise, ActivationsMatchReferenceFormulasAndDifferentiate) {
  Generator g(4);
  check_unary(nn_core::relu, relu_ref, random_input_away_from(Shape{4, 6}, g, {0.0f}));
  check_unary(nn_core::tanh, tanh_ref, random_input(Shape{4, 6}, g, 2.0f));
  check_unary(nn_core::sigmoid, sigmoid_ref, random_input(Shape{4, 6}, g, 3.0f));
  check_unary(nn_core::silu, silu_ref, random_input(Shape{4, 6}, g, 3.0f));
  check_unary(nn_core::gelu, gelu_ref, random_input(Shape{4, 6}, g, 3.0f));
  check_unary(nn_core::softplus, softplus_ref, random_input(Shape{4, 6}, g, 3.0f));
  check_unary(nn_core::mish, mish_ref, random_input(Shape{4, 6}, g, 3.0f));
}

TEST(Elementwise, SoftplusAndMishStayFiniteForLargeInputs) {
  const Tensor x = Tensor::from_vector(Shape{3}, {-100.0f, 50.0f, 100.0f});
  const Tensor s = nn_core::softplus(x);
  const Tensor m = nn_core::mish(x);
  EXPECT_NEAR(s.data()[0], 0.0f, 1e-30f);
  EXPECT_FLOAT_EQ(s.data()[2], 100.0f);
  EXPECT_FLOAT_EQ(m.data()[2], 100.0f);
  EXPECT_NEAR(m.data()[0], 0.0f, 1e-30f);
}
