#include <gtest/gtest.h>

#include "ddpm_policy/dependency_check.hpp"

TEST(DependencyCheck, NnCoreIsLinked) {
  EXPECT_FLOAT_EQ(ddpm_policy::nn_core_link_check(), 91.0f);
}
