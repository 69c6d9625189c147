#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;
using nn_core::testing::random_input_away_from;

namespace {
using BinaryFn = Tensor (*)(const Tensor&, const Tensor&);

struct BroadcastCase {
  Shape a;
  Shape b;
};

const BroadcastCase kCases[] = {
    {Shape{3, 4}, Shape{3, 4}}, {Shape{5, 3}, Shape{3}},       {Shape{2, 3, 4}, Shape{4}},
    {Shape{4, 3}, Shape{4, 1}}, {Shape{2, 1, 4}, Shape{3, 1}}, {Shape{3}, Shape{2, 3}},
    {Shape{2, 3}, Shape{}},     {Shape{}, Shape{2, 3}},        {Shape{2, 2, 3, 2}, Shape{2, 1, 2}},
};

void check_all_broadcasts(BinaryFn fn, bool positive_b) {
  Generator g(11);
  for (const BroadcastCase& c : kCases) {
    Tensor a = random_input(c.a, g);
    Tensor b = random_input(c.b, g);
    if (positive_b) {
      for (int64_t i = 0; i < b.numel(); ++i) b.data()[i] = 0.5f + std::abs(b.data()[i]);
    }
    EXPECT_TRUE(gradcheck([fn](const std::vector<Tensor>& in) { return fn(in[0], in[1]); }, {a, b}))
        << c.a.str() << " with " << c.b.str();
  }
}
}  // namespace

TEST(Arithmetic, AddGradientMatchesFiniteDifferencesUnderBroadcasting) {
  check_all_broadcasts(nn_core::add, false);
}
TEST(Arithmetic, SubGradientMatchesFiniteDifferencesUnderBroadcasting) {
  check_all_broadcasts(nn_core::sub, false);
}
TEST(Arithmetic, MulGradientMatchesFiniteDifferencesUnderBroadcasting) {
  check_all_broadcasts(nn_core::mul, false);
}
TEST(Arithmetic, DivGradientMatchesFiniteDifferencesUnderBroadcasting) {
  check_all_broadcasts(nn_core::div, true);
}

TEST(Arithmetic, MinimumAndMaximumGradientsMatchFiniteDifferencesAwayFromTies) {
  Generator g(3);
  Tensor a = random_input(Shape{4, 5}, g);
  Tensor b = random_input(Shape{5}, g);
  for (int64_t i = 0; i < a.numel(); ++i) {
    const float other = b.data()[i % 5];
    if (std::abs(a.data()[i] - other) < 0.05f) a.data()[i] = other + 0.2f;
  }
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::minimum(in[0], in[1]); }, {a, b}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::maximum(in[0], in[1]); }, {a, b}));
}

TEST(Arithmetic, MinimumSplitsTheGradientOnTiesLikeTorch) {
  Tensor a = Tensor::from_vector(Shape{2}, {1.0f, 2.0f}).set_requires_grad(true);
  Tensor b = Tensor::from_vector(Shape{2}, {1.0f, 3.0f}).set_requires_grad(true);
  nn_core::sum(nn_core::minimum(a, b)).backward();
  EXPECT_EQ(a.grad().to_vector(), (std::vector<float>{0.5f, 1.0f}));
  EXPECT_EQ(b.grad().to_vector(), (std::vector<float>{0.5f, 0.0f}));
}

TEST(Arithmetic, ScalarOperatorsComputeAndDifferentiate) {
  Generator g(5);
  Tensor x = random_input_away_from(Shape{3, 2}, g, {0.0f}, 0.3f);
  const Tensor y = (2.0f - x) * 3.0f + 1.0f;
  for (int64_t i = 0; i < x.numel(); ++i) {
    EXPECT_FLOAT_EQ(y.data()[i], (2.0f - x.data()[i]) * 3.0f + 1.0f);
  }
  EXPECT_TRUE(gradcheck([](const auto& in) { return (2.0f - in[0]) * 3.0f / 4.0f - 1.0f; }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return 2.0f / in[0]; }, {x}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return -in[0]; }, {x}));
}

TEST(Arithmetic, BroadcastValuesFollowNumpy) {
  const Tensor a = Tensor::from_vector(Shape{2, 1}, {1.0f, 2.0f});
  const Tensor b = Tensor::from_vector(Shape{3}, {10.0f, 20.0f, 30.0f});
  const Tensor c = a + b;
  EXPECT_EQ(c.shape(), (Shape{2, 3}));
  EXPECT_EQ(c.to_vector(), (std::vector<float>{11, 21, 31, 12, 22, 32}));
}

TEST(Arithmetic, IncompatibleShapesThrowNamingBoth) {
  const Tensor a = Tensor::zeros(Shape{2, 3});
  const Tensor b = Tensor::zeros(Shape{4});
  EXPECT_THAT([&] { nn_core::add(a, b); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("add: shapes [2, 3] and [4] do not broadcast")));
}

TEST(Arithmetic, GradientsHoldOnRandomBroadcastShapes) {
  Generator g(99);
  for (int trial = 0; trial < 20; ++trial) {
    const int rank = 1 + static_cast<int>(g.below(4));
    std::vector<int64_t> a_dims, b_dims;
    for (int i = 0; i < rank; ++i) a_dims.push_back(1 + static_cast<int64_t>(g.below(3)));
    // b: a suffix of a's dimensions, each kept or stretched from 1.
    const int b_rank = 1 + static_cast<int>(g.below(rank));
    for (int i = rank - b_rank; i < rank; ++i) b_dims.push_back(g.below(2) ? a_dims[i] : 1);
    Tensor a = random_input(Shape(a_dims), g);
    Tensor b = random_input(Shape(b_dims), g);
    // Keep both operands away from 0: each is a divisor in one of the two orders below.
    for (int64_t i = 0; i < b.numel(); ++i) b.data()[i] = 0.5f + std::abs(b.data()[i]);
    for (int64_t i = 0; i < a.numel(); ++i) a.data()[i] += a.data()[i] < 0 ? -0.5f : 0.5f;
    for (BinaryFn fn : {BinaryFn(nn_core::add), BinaryFn(nn_core::sub), BinaryFn(nn_core::mul),
                        BinaryFn(nn_core::div)}) {
      EXPECT_TRUE(gradcheck([fn](const auto& in) { return fn(in[0], in[1]); }, {a, b}))
          << a.shape().str() << " with " << b.shape().str();
      EXPECT_TRUE(gradcheck([fn](const auto& in) { return fn(in[1], in[0]); }, {a, b}))
          << b.shape().str() << " with " << a.shape().str();
    }
  }
}
