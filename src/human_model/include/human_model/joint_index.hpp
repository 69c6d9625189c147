#pragma once
// Joint and link indices of the body, identical to PyBullet's indices for Assistive Gym's human
// (reference section 3.2): joint i moves link i, link -1 is the base (chest). Joint 24 is fixed.
#include <array>

namespace human_model {

constexpr int kNumJoints = 42;  // 41 revolute + 1 fixed; also the number of links besides the base
constexpr int kBaseLink = -1;   // the chest

namespace joint {
constexpr int kRightPecsX = 0, kRightPecsY = 1, kRightPecsZ = 2;
constexpr int kRightShoulderX = 3, kRightShoulderY = 4, kRightShoulderZ = 5;
constexpr int kRightElbow = 6, kRightForearm = 7, kRightWristX = 8, kRightWristY = 9;
constexpr int kLeftPecsX = 10, kLeftPecsY = 11, kLeftPecsZ = 12;
constexpr int kLeftShoulderX = 13, kLeftShoulderY = 14, kLeftShoulderZ = 15;
constexpr int kLeftElbow = 16, kLeftForearm = 17, kLeftWristX = 18, kLeftWristY = 19;
constexpr int kNeck = 20, kHeadX = 21, kHeadY = 22, kHeadZ = 23;
constexpr int kStomachFixed = 24;
constexpr int kWaistX = 25, kWaistY = 26, kWaistZ = 27;
constexpr int kRightHipX = 28, kRightHipY = 29, kRightHipZ = 30, kRightKnee = 31;
constexpr int kRightAnkleX = 32, kRightAnkleY = 33, kRightAnkleZ = 34;
constexpr int kLeftHipX = 35, kLeftHipY = 36, kLeftHipZ = 37, kLeftKnee = 38;
constexpr int kLeftAnkleX = 39, kLeftAnkleY = 40, kLeftAnkleZ = 41;
}  // namespace joint

/// Links that carry a body part (reference section 3.2, `human.py` attribute names).
namespace link {
constexpr int kRightPecs = 2, kRightUpperArm = 5, kRightForearm = 7, kRightHand = 9;
constexpr int kLeftPecs = 12, kLeftUpperArm = 15, kLeftForearm = 17, kLeftHand = 19;
constexpr int kNeck = 20, kHead = 23, kStomach = 24, kHips = 27;
constexpr int kRightThigh = 30, kRightShin = 31, kRightFoot = 34;
constexpr int kLeftThigh = 37, kLeftShin = 38, kLeftFoot = 41;
}  // namespace link

/// Joints whose limits the `limits` impairment scales (reference section 3.4): 0-23.
constexpr int kNumScalableJoints = 24;

/// Joint groups of `human.py`, used as controllable joints by the tasks.
constexpr std::array<int, 10> kRightArmJoints = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
constexpr std::array<int, 10> kLeftArmJoints = {10, 11, 12, 13, 14, 15, 16, 17, 18, 19};
constexpr std::array<int, 4> kHeadJoints = {20, 21, 22, 23};
constexpr std::array<int, 7> kRightLegJoints = {28, 29, 30, 31, 32, 33, 34};
constexpr std::array<int, 7> kLeftLegJoints = {35, 36, 37, 38, 39, 40, 41};

}  // namespace human_model
