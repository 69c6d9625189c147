#include <gtest/gtest.h>

#include "eval/dependency_check.hpp"

TEST(DependencyCheck, AssistiveSimIsLinked) {
  EXPECT_NEAR(eval::assistive_sim_link_check(), 1.0, 1e-6);
}
