#include <gtest/gtest.h>

#include "human_model/joint_index.hpp"
#include "human_model/self_collision.hpp"

using human_model::kBaseLink;
using human_model::self_collision_enabled;

TEST(SelfCollision, IsSymmetric) {
  for (int a = kBaseLink; a < human_model::kNumJoints; ++a) {
    for (int b = kBaseLink; b < human_model::kNumJoints; ++b) {
      EXPECT_EQ(self_collision_enabled(a, b), self_collision_enabled(b, a)) << a << ' ' << b;
    }
  }
}

TEST(SelfCollision, OnlyLimbsCollideWithTheReferencePartners) {
  namespace link = human_model::link;
  EXPECT_TRUE(self_collision_enabled(link::kRightForearm, kBaseLink));
  EXPECT_TRUE(self_collision_enabled(link::kRightHand, link::kHead));
  EXPECT_TRUE(self_collision_enabled(link::kRightHand, link::kLeftHand));
  EXPECT_FALSE(self_collision_enabled(link::kRightUpperArm, link::kRightPecs));
  EXPECT_TRUE(self_collision_enabled(link::kLeftHand, link::kRightPecs));
  EXPECT_TRUE(self_collision_enabled(link::kRightShin, link::kLeftShin));
  EXPECT_TRUE(self_collision_enabled(link::kRightThigh, link::kRightHand));
  EXPECT_FALSE(self_collision_enabled(link::kRightThigh, link::kHips));
  EXPECT_FALSE(self_collision_enabled(link::kHead, kBaseLink));
  EXPECT_FALSE(self_collision_enabled(link::kNeck, link::kHead));
  EXPECT_FALSE(self_collision_enabled(link::kRightForearm, link::kRightHand));
  int enabled = 0;
  for (int a = kBaseLink; a < human_model::kNumJoints; ++a) {
    for (int b = a + 1; b < human_model::kNumJoints; ++b) enabled += self_collision_enabled(a, b);
  }
  // Unordered pairs, each limb's partners minus those already counted from an earlier limb:
  // right arm 7 x 33; left arm 7 x 33 - 49 (right arm); right leg 7 x 32 - 2 x 49 (both arms);
  // left leg 7 x 32 - 3 x 49 (both arms, right leg).
  EXPECT_EQ(enabled, 231 + 182 + 126 + 77);
}
