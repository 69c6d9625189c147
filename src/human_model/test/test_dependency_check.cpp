#include <gtest/gtest.h>

#include "human_model/dependency_check.hpp"

TEST(DependencyCheck, UrdfdomParsesSingleLinkBody) {
  EXPECT_EQ(human_model::urdf_link_count_check(R"(<robot name="h"><link name="torso"/></robot>)"), 1);
}
