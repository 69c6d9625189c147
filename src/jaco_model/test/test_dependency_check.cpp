#include <gtest/gtest.h>

#include <stdexcept>

#include "jaco_model/dependency_check.hpp"

TEST(DependencyCheck, UrdfdomParsesTwoLinkRobot) {
  const char* urdf = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  EXPECT_EQ(jaco_model::urdf_joint_count_check(urdf), 1);
  EXPECT_THROW(jaco_model::urdf_joint_count_check("<robot"), std::invalid_argument);
}

TEST(DependencyCheck, AssimpReadsObjTriangle) {
  EXPECT_EQ(jaco_model::assimp_vertex_count_check("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 3);
}
