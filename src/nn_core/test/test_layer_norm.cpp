#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(LayerNorm, NormalisesEachRowToZeroMeanUnitVariance) {
  Generator g(1);
  const Tensor x = Tensor::randn(Shape{4, 8}, g);
  const Tensor y = nn_core::layer_norm(x, Tensor(), Tensor());
  for (int r = 0; r < 4; ++r) {
    double m = 0, v = 0;
    for (int i = 0; i < 8; ++i) m += y.data()[r * 8 + i];
    for (int i = 0; i < 8; ++i) v += std::pow(y.data()[r * 8 + i] - m / 8, 2);
    EXPECT_NEAR(m / 8, 0.0, 1e-6);
    EXPECT_NEAR(v / 8, 1.0, 1e-3);
  }
}

TEST(LayerNorm, GradientsMatchFiniteDifferencesWithAndWithoutAffine) {
  Generator g(2);
  const Tensor x = random_input(Shape{2, 3, 6}, g);
  const Tensor w = random_input(Shape{6}, g);
  const Tensor b = random_input(Shape{6}, g);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::layer_norm(in[0], in[1], in[2]); },
                        {x, w, b}));
  EXPECT_TRUE(gradcheck(
      [](const auto& in) { return nn_core::layer_norm(in[0], Tensor(), Tensor()); }, {x}));
}

TEST(LayerNorm, ModuleStartsAsPlainNormalisationAndNamesItsParameters) {
  nn_core::LayerNorm norm(6);
  const auto named = norm.named_parameters();
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0].first, "weight");
  EXPECT_EQ(norm.weight.to_vector(), std::vector<float>(6, 1.0f));
  Generator g(3);
  const Tensor x = random_input(Shape{3, 6}, g);
  EXPECT_EQ(norm.forward(x).to_vector(), nn_core::layer_norm(x, Tensor(), Tensor()).to_vector());
  EXPECT_TRUE(
      gradcheck([&](const auto& in) { return norm.forward(in[0]); }, {x, norm.weight, norm.bias}));
  EXPECT_THAT([&] { nn_core::layer_norm(x, Tensor::ones(Shape{5}), Tensor::zeros(Shape{5})); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("[6]")));
}
