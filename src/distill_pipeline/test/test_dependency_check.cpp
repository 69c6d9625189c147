#include <gtest/gtest.h>

#include "distill_pipeline/dependency_check.hpp"

TEST(DependencyCheck, EveryComposedPackageIsLinked) {
  EXPECT_NEAR(distill_pipeline::workspace_link_check(), 274.0, 1e-4);
}
