#include <gtest/gtest.h>

#include "ppo/dependency_check.hpp"

TEST(DependencyCheck, NnCoreIsLinked) {
  EXPECT_FLOAT_EQ(ppo::nn_core_link_check(), 91.0f);
}
