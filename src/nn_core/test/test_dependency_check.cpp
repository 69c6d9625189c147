#include <gtest/gtest.h>

#include "nn_core/dependency_check.hpp"

TEST(DependencyCheck, EigenMatmulTraceIsSumOfSquares) {
  EXPECT_FLOAT_EQ(nn_core::eigen_matmul_trace_check(), 91.0f);
}
