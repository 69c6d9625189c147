#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(Matmul, MultipliesHandComputedMatrices) {
  const Tensor a = Tensor::from_vector(Shape{2, 3}, {1, 2, 3, 4, 5, 6});
  const Tensor b = Tensor::from_vector(Shape{3, 2}, {7, 8, 9, 10, 11, 12});
  EXPECT_EQ(nn_core::matmul(a, b).to_vector(), (std::vector<float>{58, 64, 139, 154}));
}

TEST(Matmul, GradientsMatchFiniteDifferencesFor2dFoldedAndBatchedShapes) {
  Generator g(21);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::matmul(in[0], in[1]); },
                        {random_input(Shape{3, 5}, g), random_input(Shape{5, 4}, g)}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::matmul(in[0], in[1]); },
                        {random_input(Shape{2, 3, 5}, g), random_input(Shape{5, 2}, g)}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::matmul(in[0], in[1]); },
                        {random_input(Shape{2, 2, 3, 4}, g), random_input(Shape{2, 2, 4, 3}, g)}));
}

TEST(Matmul, BatchedProductEqualsPerBatchProducts) {
  Generator g(22);
  const Tensor a = Tensor::randn(Shape{3, 2, 4}, g);
  const Tensor b = Tensor::randn(Shape{3, 4, 5}, g);
  const Tensor c = nn_core::matmul(a, b);
  for (int64_t i = 0; i < 3; ++i) {
    const Tensor ci = nn_core::matmul(nn_core::squeeze(nn_core::slice(a, 0, i, i + 1), 0),
                                      nn_core::squeeze(nn_core::slice(b, 0, i, i + 1), 0));
    for (int64_t j = 0; j < ci.numel(); ++j) EXPECT_FLOAT_EQ(c.data()[i * 10 + j], ci.data()[j]);
  }
}

TEST(Matmul, MismatchedInnerDimensionsThrowWithBothShapes) {
  EXPECT_THAT(
      [] {
        nn_core::matmul(Tensor::zeros(Shape{2, 3}), Tensor::zeros(Shape{4, 2}));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("inner dimensions differ: [2, 3] and [4, 2]")));
  EXPECT_THROW(nn_core::matmul(Tensor::zeros(Shape{2, 2, 3}), Tensor::zeros(Shape{3, 3, 2})),
               std::invalid_argument);
}

TEST(Linear, OpEqualsMatmulWithTransposedWeightPlusBias) {
  Generator g(23);
  const Tensor x = Tensor::randn(Shape{4, 3}, g);
  const Tensor w = Tensor::randn(Shape{2, 3}, g);
  const Tensor b = Tensor::randn(Shape{2}, g);
  const Tensor y = nn_core::linear(x, w, b);
  const Tensor reference = nn_core::matmul(x, nn_core::transpose(w, 0, 1)) + b;
  for (int64_t i = 0; i < y.numel(); ++i) EXPECT_NEAR(y.data()[i], reference.data()[i], 1e-5);
}

TEST(Linear, OpGradientsMatchFiniteDifferencesWithAndWithoutBias) {
  Generator g(24);
  EXPECT_TRUE(gradcheck(
      [](const auto& in) { return nn_core::linear(in[0], in[1], in[2]); },
      {random_input(Shape{2, 3, 4}, g), random_input(Shape{5, 4}, g), random_input(Shape{5}, g)}));
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::linear(in[0], in[1]); },
                        {random_input(Shape{3, 4}, g), random_input(Shape{2, 4}, g)}));
}

TEST(Linear, OpRejectsMismatchedShapes) {
  EXPECT_THAT(
      [] {
        nn_core::linear(Tensor::zeros(Shape{2, 3}), Tensor::zeros(Shape{4, 5}));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("input [2, 3], weight [4, 5]")));
  EXPECT_THROW(nn_core::linear(Tensor::zeros(Shape{2, 3}), Tensor::zeros(Shape{4, 3}),
                               Tensor::zeros(Shape{3})),
               std::invalid_argument);
}

TEST(Linear, FewRowKernelAgreesWithTheBatchedProduct) {
  Generator g(25);
  const Tensor w = Tensor::randn(Shape{37, 29}, g);
  const Tensor b = Tensor::randn(Shape{37}, g);
  const Tensor batch = Tensor::randn(Shape{9, 29}, g);
  const Tensor all = nn_core::linear(batch, w, b);
  for (int64_t rows : {1, 3, 4}) {
    const Tensor few = nn_core::linear(nn_core::slice(batch, 0, 0, rows), w, b);
    for (int64_t i = 0; i < few.numel(); ++i) EXPECT_NEAR(few.data()[i], all.data()[i], 1e-4);
  }
}

TEST(Linear, PanelKernelPathsMatchDoublePrecisionProductsAndGradients) {
  // Training batches (>= 64 rows: x W^T) and inference chunks (5 to 63 rows: W x^T), with row
  // and column counts that leave partial register blocks of both widths (8 x 32 and 16 x 16)
  // and a depth over one pass (> 256).
  for (const auto& [rows, in, out] : {std::tuple<int64_t, int64_t, int64_t>{70, 37, 45},
                                      std::tuple<int64_t, int64_t, int64_t>{129, 300, 7},
                                      std::tuple<int64_t, int64_t, int64_t>{16, 37, 45},
                                      std::tuple<int64_t, int64_t, int64_t>{40, 300, 7},
                                      std::tuple<int64_t, int64_t, int64_t>{5, 20, 33}}) {
    Generator g(static_cast<uint64_t>(rows));
    Tensor x = Tensor::randn(Shape{rows, in}, g).set_requires_grad();
    Tensor w = Tensor::randn(Shape{out, in}, g).set_requires_grad();
    Tensor b = Tensor::randn(Shape{out}, g).set_requires_grad();
    const Tensor r = Tensor::randn(Shape{rows, out}, g);
    const Tensor y = nn_core::linear(x, w, b);
    nn_core::sum(y * r).backward();
    const float* xd = x.data();
    const float* wd = w.data();
    const float* rd = r.data();
    double worst_y = 0, worst_gx = 0, worst_gw = 0, worst_gb = 0;
    for (int64_t i = 0; i < rows; ++i) {
      for (int64_t o = 0; o < out; ++o) {
        double expected = b.data()[o];
        for (int64_t k = 0; k < in; ++k) expected += double(xd[i * in + k]) * wd[o * in + k];
        worst_y = std::max(worst_y, std::abs(expected - y.data()[i * out + o]));
      }
      for (int64_t k = 0; k < in; ++k) {
        double expected = 0;  // gx = r W
        for (int64_t o = 0; o < out; ++o) expected += double(rd[i * out + o]) * wd[o * in + k];
        worst_gx = std::max(worst_gx, std::abs(expected - x.grad_data()[i * in + k]));
      }
    }
    for (int64_t o = 0; o < out; ++o) {
      double bias_grad = 0;
      for (int64_t i = 0; i < rows; ++i) bias_grad += rd[i * out + o];
      worst_gb = std::max(worst_gb, std::abs(bias_grad - b.grad_data()[o]));
      for (int64_t k = 0; k < in; ++k) {
        double expected = 0;  // gw = r^T x
        for (int64_t i = 0; i < rows; ++i) expected += double(rd[i * out + o]) * xd[i * in + k];
        worst_gw = std::max(worst_gw, std::abs(expected - w.grad_data()[o * in + k]));
      }
    }
    const double tolerance = 2e-6 * static_cast<double>(std::max({rows, in, out}));
    EXPECT_LT(worst_y, tolerance) << rows << "x" << in << "x" << out;
    EXPECT_LT(worst_gx, tolerance);
    EXPECT_LT(worst_gw, tolerance);
    EXPECT_LT(worst_gb, tolerance);
  }
}
