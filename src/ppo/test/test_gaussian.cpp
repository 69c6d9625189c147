#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nn_core/reduction.hpp>

#include "ppo/gaussian.hpp"

namespace {

nn_core::Tensor tensor(std::initializer_list<std::int64_t> shape, std::vector<float> values) {
  return nn_core::Tensor::from_vector(nn_core::Shape(shape), values);
}

double normal_log_density(double x, double mean, double log_std) {
  const double z = (x - mean) / std::exp(log_std);
  return -0.5 * z * z - log_std - 0.5 * std::log(2.0 * M_PI);
}

}  // namespace

TEST(Gaussian, LogProbSumsPerDimensionDensities) {
  const auto actions = tensor({2, 2}, {0.5f, -1.0f, 2.0f, 0.0f});
  const auto mean = tensor({2, 2}, {0.0f, -0.5f, 1.0f, 0.25f});
  const auto log_std = tensor({1, 2}, {0.1f, -0.7f});
  const auto log_prob = ppo::gaussian_log_prob(actions, mean, log_std);
  ASSERT_EQ(log_prob.numel(), 2);
  EXPECT_NEAR(log_prob.data()[0],
              normal_log_density(0.5, 0.0, 0.1) + normal_log_density(-1.0, -0.5, -0.7), 1e-5);
  EXPECT_NEAR(log_prob.data()[1],
              normal_log_density(2.0, 1.0, 0.1) + normal_log_density(0.0, 0.25, -0.7), 1e-5);
}

TEST(Gaussian, EntropyIsHalfLogTwoPiEPlusLogStdPerDimension) {
  const auto log_std = tensor({1, 3}, {0.0f, 0.5f, -1.0f});
  const double per_dim = 0.5 + 0.5 * std::log(2.0 * M_PI);
  EXPECT_NEAR(ppo::gaussian_entropy(log_std).item(), 3 * per_dim - 0.5, 1e-5);
}

TEST(Gaussian, LogProbOfNoiseMatchesLogProbOfTheAction) {
  const float noise[] = {0.3f, -1.2f};
  const float log_std[] = {-0.2f, 0.4f};
  const float mean[] = {1.0f, -2.0f};
  const auto action = tensor({1, 2}, {mean[0] + std::exp(log_std[0]) * noise[0],
                                      mean[1] + std::exp(log_std[1]) * noise[1]});
  const double from_tensors = ppo::gaussian_log_prob(action, tensor({1, 2}, {mean[0], mean[1]}),
                                                     tensor({1, 2}, {log_std[0], log_std[1]}))
                                  .item();
  EXPECT_NEAR(ppo::gaussian_log_prob_of_noise(noise, log_std, 2), from_tensors, 1e-5);
}

TEST(Gaussian, LogProbGradientsMatchCentralDifferences) {
  auto mean = tensor({2, 2}, {0.1f, -0.3f, 0.7f, 0.2f});
  auto log_std = tensor({1, 2}, {0.2f, -0.4f});
  mean.set_requires_grad();
  log_std.set_requires_grad();
  const auto actions = tensor({2, 2}, {0.5f, -1.0f, 1.5f, 0.0f});
  nn_core::sum(ppo::gaussian_log_prob(actions, mean, log_std)).backward();
  const auto objective = [&] {
    return static_cast<double>(nn_core::sum(ppo::gaussian_log_prob(actions, mean, log_std)).item());
  };
  for (nn_core::Tensor* parameter : {&mean, &log_std}) {
    const std::vector<float> grad = parameter->grad().to_vector();
    for (std::int64_t i = 0; i < parameter->numel(); ++i) {
      const float saved = parameter->data()[i];
      const float h = 1e-2f;
      parameter->data()[i] = saved + h;
      const double up = objective();
      parameter->data()[i] = saved - h;
      const double down = objective();
      parameter->data()[i] = saved;
      EXPECT_NEAR(grad[i], (up - down) / (2 * h), 2e-3) << "element " << i;
    }
  }
}
