#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::DiagGaussian;
using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(DiagGaussian, LogProbAndEntropyMatchTheClosedForm) {
  const Tensor mean = Tensor::from_vector(Shape{2, 2}, {0.0f, 1.0f, -1.0f, 2.0f});
  const Tensor log_std = Tensor::from_vector(Shape{2}, {0.0f, std::log(2.0f)});
  const Tensor value = Tensor::from_vector(Shape{2, 2}, {0.5f, 0.0f, -1.0f, 5.0f});
  const DiagGaussian dist(mean, log_std);
  const Tensor lp = dist.log_prob(value);
  auto log_normal = [](double x, double mu, double sigma) {
    return -0.5 * std::pow((x - mu) / sigma, 2) - std::log(sigma) - 0.5 * std::log(2 * M_PI);
  };
  EXPECT_NEAR(lp.data()[0], log_normal(0.5, 0, 1) + log_normal(0, 1, 2), 1e-5);
  EXPECT_NEAR(lp.data()[1], log_normal(-1, -1, 1) + log_normal(5, 2, 2), 1e-5);
  const double h = 0.5 + 0.5 * std::log(2 * M_PI);
  EXPECT_NEAR(dist.entropy().data()[0], 2 * h + std::log(2.0), 1e-5);
  EXPECT_EQ(dist.entropy().shape(), (Shape{2}));
}

TEST(DiagGaussian, GradientsMatchFiniteDifferencesForSharedAndPerRowLogStd) {
  Generator g(1);
  const Tensor mean = random_input(Shape{3, 4}, g);
  const Tensor value = random_input(Shape{3, 4}, g);
  for (Shape ls_shape : {Shape{4}, Shape{3, 4}}) {
    const Tensor log_std = random_input(ls_shape, g, 0.3f);
    EXPECT_TRUE(gradcheck([](const auto& in) { return DiagGaussian(in[0], in[1]).log_prob(in[2]); },
                          {mean, log_std, value}));
    EXPECT_TRUE(
        gradcheck([&](const auto& in) { return DiagGaussian(mean, in[0]).entropy(); }, {log_std}));
  }
}

TEST(DiagGaussian, SamplesHaveTheRequestedMeanAndSpread) {
  Generator g(2);
  const int64_t n = 20000;
  const Tensor mean = Tensor::full(Shape{n, 1}, 3.0f);
  const Tensor log_std = Tensor::full(Shape{1}, std::log(0.5f));
  const Tensor s = DiagGaussian(mean, log_std).sample(g);
  EXPECT_FALSE(s.requires_grad());
  double m = 0, m2 = 0;
  for (float v : s.to_vector()) {
    m += v;
    m2 += double(v) * v;
  }
  m /= n;
  EXPECT_NEAR(m, 3.0, 0.02);
  EXPECT_NEAR(std::sqrt(m2 / n - m * m), 0.5, 0.01);
}

TEST(DiagGaussian, RejectsMismatchedShapes) {
  EXPECT_THAT(
      [] {
        DiagGaussian(Tensor::zeros(Shape{2, 3}), Tensor::zeros(Shape{2}));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("got mean [2, 3], log_std [2]")));
  const DiagGaussian dist(Tensor::zeros(Shape{2, 3}), Tensor::zeros(Shape{3}));
  EXPECT_THROW(dist.log_prob(Tensor::zeros(Shape{3, 3})), std::invalid_argument);
}

TEST(MseLoss, EqualsTheMeanSquaredDifferenceAndDifferentiates) {
  Generator g(3);
  const Tensor p = random_input(Shape{4, 3}, g);
  const Tensor t = random_input(Shape{4, 3}, g);
  const Tensor reference = nn_core::mean(nn_core::square(p - t));
  EXPECT_NEAR(nn_core::mse_loss(p, t).item(), reference.item(), 1e-6);
  EXPECT_TRUE(gradcheck([](const auto& in) { return nn_core::mse_loss(in[0], in[1]); }, {p, t}));
  EXPECT_THROW(nn_core::mse_loss(p, Tensor::zeros(Shape{3, 4})), std::invalid_argument);
}
