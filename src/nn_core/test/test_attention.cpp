#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::AttentionOptions;
using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

namespace {
/// The same attention composed from generic ops: split heads, matmul, masked softmax, merge.
Tensor reference_attention(const Tensor& q, const Tensor& k, const Tensor& v, int64_t heads,
                           const Tensor& mask) {
  const int64_t b = q.size(0), t = q.size(1), s = k.size(1), e = q.size(2), d = e / heads;
  auto split = [&](const Tensor& x, int64_t len) {
    return nn_core::permute(nn_core::reshape(x, {b, len, heads, d}), {0, 2, 1, 3});
  };
  Tensor scores = nn_core::matmul(split(q, t), nn_core::transpose(split(k, s), 2, 3)) *
                  (1.0f / std::sqrt(static_cast<float>(d)));
  const Tensor p =
      mask.defined() ? nn_core::masked_softmax(scores, mask) : nn_core::softmax(scores);
  return nn_core::reshape(nn_core::permute(nn_core::matmul(p, split(v, s)), {0, 2, 1, 3}),
                          {b, t, e});
}
}  // namespace

TEST(Attention, FusedOpEqualsTheComposedReference) {
  Generator g(1);
  const Tensor q = Tensor::randn(Shape{2, 5, 8}, g);
  const Tensor k = Tensor::randn(Shape{2, 3, 8}, g);
  const Tensor v = Tensor::randn(Shape{2, 3, 8}, g);
  Tensor mask = Tensor::zeros(Shape{5, 3});
  mask.data()[1] = 1.0f;
  mask.data()[14] = 1.0f;
  for (const Tensor& m : {Tensor(), mask}) {
    AttentionOptions options;
    options.num_heads = 2;
    options.mask = m;
    const Tensor fused = nn_core::scaled_dot_product_attention(q, k, v, options);
    const Tensor reference = reference_attention(q, k, v, 2, m);
    ASSERT_EQ(fused.shape(), reference.shape());
    for (int64_t i = 0; i < fused.numel(); ++i) {
      EXPECT_NEAR(fused.data()[i], reference.data()[i], 1e-5);
    }
  }
}

TEST(Attention, GradientsMatchFiniteDifferencesWithCausalMaskAndDropout) {
  Generator g(2);
  const Tensor q = random_input(Shape{2, 4, 6}, g);
  const Tensor k = random_input(Shape{2, 4, 6}, g);
  const Tensor v = random_input(Shape{2, 4, 6}, g);
  const Tensor mask = nn_core::causal_mask(4);
  EXPECT_TRUE(gradcheck(
      [&](const auto& in) {
        AttentionOptions options;
        options.num_heads = 3;
        options.mask = mask;
        return nn_core::scaled_dot_product_attention(in[0], in[1], in[2], options);
      },
      {q, k, v}));
  EXPECT_TRUE(gradcheck(
      [&](const auto& in) {
        Generator fixed(5);  // the same dropout mask on every evaluation
        AttentionOptions options;
        options.num_heads = 2;
        options.dropout = 0.3f;
        options.generator = &fixed;
        return nn_core::scaled_dot_product_attention(in[0], in[1], in[2], options);
      },
      {q, k, v}));
}

TEST(Attention, RejectsBadShapesHeadsAndMasks) {
  const Tensor q = Tensor::zeros(Shape{1, 2, 4});
  AttentionOptions options;
  options.num_heads = 3;
  EXPECT_THAT([&] { nn_core::scaled_dot_product_attention(q, q, q, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("num_heads 3 must divide E = 4")));
  options.num_heads = 2;
  options.mask = Tensor::zeros(Shape{3, 3});
  EXPECT_THROW(nn_core::scaled_dot_product_attention(q, q, q, options), std::invalid_argument);
  options.mask = Tensor();
  EXPECT_THROW(nn_core::scaled_dot_product_attention(q, Tensor::zeros(Shape{1, 2, 6}), q, options),
               std::invalid_argument);
}
