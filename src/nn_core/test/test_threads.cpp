#include <gtest/gtest.h>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;
using nn_core::Tensor;

namespace {
/// Forward and all gradients of a linear layer large enough to be split across threads.
std::vector<std::vector<float>> run_large_linear(int threads) {
  nn_core::set_num_threads(threads);
  nn_core::Generator g(1);
  nn_core::Linear layer(256, 256, g);
  Tensor x = Tensor::randn(Shape{160, 256}, g).set_requires_grad(true);
  const Tensor y = layer.forward(x);
  nn_core::sum(nn_core::square(y)).backward();
  nn_core::set_num_threads(1);
  return {y.to_vector(), x.grad().to_vector(), layer.weight.grad().to_vector(),
          layer.bias.grad().to_vector()};
}
}  // namespace

TEST(Threads, LargeLinearGivesTheSameResultsOnSeveralThreads) {
  const auto one = run_large_linear(1);
  const auto three = run_large_linear(3);
  for (size_t t = 0; t < one.size(); ++t) {
    ASSERT_EQ(one[t].size(), three[t].size());
    for (size_t i = 0; i < one[t].size(); ++i) {
      ASSERT_NEAR(one[t][i], three[t][i], 1e-4 * (1.0 + std::abs(one[t][i]))) << t << " " << i;
    }
  }
  EXPECT_EQ(run_large_linear(3), three);  // deterministic for a fixed count
}

TEST(Threads, CountDefaultsToOneAndRejectsNonsense) {
  EXPECT_EQ(nn_core::num_threads(), 1);
  EXPECT_THROW(nn_core::set_num_threads(0), std::invalid_argument);
  EXPECT_EQ(nn_core::num_threads(), 1);
}

TEST(Threads, ScopedCountPutsBackTheCountItFound) {
  nn_core::set_num_threads(3);
  {
    const nn_core::ScopedNumThreads scoped(2);
    EXPECT_EQ(nn_core::num_threads(), 2);
  }
  EXPECT_EQ(nn_core::num_threads(), 3);
  nn_core::set_num_threads(1);
  EXPECT_THROW(nn_core::ScopedNumThreads(0), std::invalid_argument);
  EXPECT_EQ(nn_core::num_threads(), 1);
}
