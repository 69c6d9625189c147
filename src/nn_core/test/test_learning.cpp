#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;

TEST(Learning, MlpFitsASineRegression) {
  Generator g(1);
  auto net = nn_core::make_mlp({1, {32, 32}, 1, nn_core::Activation::kTanh}, g);
  nn_core::Adam adam(net->parameters(), {0.01});
  const int64_t n = 64;
  Tensor x = Tensor::empty(Shape{n, 1});
  Tensor y = Tensor::empty(Shape{n, 1});
  for (int64_t i = 0; i < n; ++i) {
    x.data()[i] = -3.0f + 6.0f * static_cast<float>(i) / (n - 1);
    y.data()[i] = std::sin(x.data()[i]);
  }
  float loss = 0.0f;
  for (int step = 0; step < 600; ++step) {
    adam.zero_grad();
    const Tensor l = nn_core::mean(nn_core::square(net->forward(x) - y));
    l.backward();
    adam.step();
    loss = l.item();
  }
  EXPECT_LT(loss, 2e-3);
}

TEST(Learning, MlpClassifiesTwoInterleavedClasses) {
  // Points inside or outside the unit circle; logistic loss on a sigmoid output.
  Generator g(2);
  auto net = nn_core::make_mlp({2, {16, 16}, 1, nn_core::Activation::kReLU}, g);
  nn_core::Adam adam(net->parameters(), {0.02});
  const int64_t n = 128;
  const Tensor x = Tensor::uniform(Shape{n, 2}, -1.5f, 1.5f, g);
  Tensor label = Tensor::empty(Shape{n, 1});
  for (int64_t i = 0; i < n; ++i) {
    const float r2 = x.data()[2 * i] * x.data()[2 * i] + x.data()[2 * i + 1] * x.data()[2 * i + 1];
    label.data()[i] = r2 < 1.0f ? 1.0f : 0.0f;
  }
  for (int step = 0; step < 400; ++step) {
    adam.zero_grad();
    const Tensor p = nn_core::clamp(nn_core::sigmoid(net->forward(x)), 1e-6f, 1.0f - 1e-6f);
    const Tensor bce =
        -nn_core::mean(label * nn_core::log(p) + (1.0f - label) * nn_core::log(1.0f - p));
    bce.backward();
    adam.step();
  }
  nn_core::NoGradGuard no_grad;
  const Tensor logits = net->forward(x);
  int correct = 0;
  for (int64_t i = 0; i < n; ++i) correct += (logits.data()[i] > 0.0f) == (label.data()[i] > 0.5f);
  EXPECT_GE(correct, 120);
}
