#include <gtest/gtest.h>

#include <cmath>

#include "nn_core/nn_core.hpp"

TEST(SinusoidalEmbedding, MatchesDiffusionPolicysFormula) {
  const nn_core::Tensor e = nn_core::sinusoidal_embedding({0.0f, 3.0f}, 8);
  EXPECT_EQ(e.shape(), (nn_core::Shape{2, 8}));
  for (int j = 0; j < 4; ++j) {
    const double f = std::exp(-j * std::log(10000.0) / 3.0);
    EXPECT_NEAR(e.data()[j], 0.0, 1e-7);
    EXPECT_NEAR(e.data()[4 + j], 1.0, 1e-7);
    EXPECT_NEAR(e.data()[8 + j], std::sin(3.0 * f), 1e-6);
    EXPECT_NEAR(e.data()[12 + j], std::cos(3.0 * f), 1e-6);
  }
  EXPECT_THROW(nn_core::sinusoidal_embedding({1.0f}, 5), std::invalid_argument);
}
