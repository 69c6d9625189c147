#include <gtest/gtest.h>

#include "assistive_sim/dependency_check.hpp"

TEST(DependencyCheck, BulletMultibodyFallsUnderGravity) {
  // 50 steps of 0.02 s: free fall of about 0.5 * 9.81 * 1^2 = 4.9 m.
  EXPECT_NEAR(assistive_sim::bullet_multibody_fall_check(50), 1.0 - 4.9, 0.3);
}

TEST(DependencyCheck, FclDistanceBetweenSpheres) {
  EXPECT_NEAR(assistive_sim::fcl_sphere_distance_check(), 1.0, 1e-6);
}
