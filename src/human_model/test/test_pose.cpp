#include <gtest/gtest.h>

#include <random>

#include "human_model/body.hpp"
#include "human_model/joint_limits.hpp"
#include "human_model/kinematics.hpp"
#include "human_model/pose.hpp"

namespace {

using human_model::Body;
using human_model::BodyParams;
using human_model::Configuration;
using human_model::Data;
using human_model::Landmark;
using human_model::Sex;
namespace joint = human_model::joint;

constexpr double kPi = 3.14159265358979323846;
double deg(double d) {
  return d * kPi / 180;
}

Eigen::Matrix3d rx(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix();
}
Eigen::Matrix3d ry(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix();
}
Eigen::Matrix3d rz(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix();
}

Configuration seated(const Body& body, uint64_t seed) {
  std::mt19937_64 rng(seed);
  return human_model::seated_wheelchair_pose(body, human_model::nominal_limits(body), rng);
}

}  // namespace

// Reference placement (feeding.py, human.py): chest (0, 0.03, 0.89 | 0.86); the head frame is
// chest + neck + head_x offsets up; the mouth is the head frame rotated by the head angles.
TEST(SeatedPose, ChestHeadAndMouthMatchTheReferencePlacementWithin1cm) {
  struct Case {
    Sex sex;
    double chest_z, neck_plus_head, mouth_y;
  };
  for (const Case& k : {Case{Sex::kMale, 0.89, 0.1515 + 0.137, -0.11},
                        Case{Sex::kFemale, 0.86, 0.132 + 0.12, -0.10}}) {
    const Body body = human_model::build_body(BodyParams{k.sex, 1.0, 1.0});
    for (uint64_t seed : {1u, 2u, 1001u}) {
      const Configuration c = seated(body, seed);
      Data data(body);
      human_model::forward_kinematics(body, data, c);
      const auto at = [&](Landmark l) { return human_model::landmark_position(body, data, l); };
      const Eigen::Vector3d chest(0, 0.03, k.chest_z);
      const Eigen::Vector3d head = chest + Eigen::Vector3d(0, 0, k.neck_plus_head);
      const Eigen::Matrix3d r =
          rx(c.q[joint::kHeadX]) * ry(c.q[joint::kHeadY]) * rz(c.q[joint::kHeadZ]);
      const Eigen::Vector3d mouth = head + r * Eigen::Vector3d(0, k.mouth_y, 0.03);
      EXPECT_LT((at(Landmark::kChest) - chest).norm(), 0.01);
      EXPECT_LT((at(Landmark::kHead) - head).norm(), 0.01);
      EXPECT_LT((at(Landmark::kMouth) - mouth).norm(), 0.01);
      EXPECT_NEAR(at(Landmark::kChest).z(), k.chest_z, 0.01);
    }
  }
}

TEST(SeatedPose, UnperturbedHeadPutsTheMouthAtTheReferenceHeight) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  Configuration c = seated(body, 4);
  c.q.segment<3>(joint::kHeadX).setZero();
  Data data(body);
  human_model::forward_kinematics(body, data, c);
  EXPECT_TRUE(human_model::landmark_position(body, data, Landmark::kMouth)
                  .isApprox(Eigen::Vector3d(0, -0.08, 1.2085), 1e-9));
}

TEST(SeatedPose, LimbsAreBentAsInTheReferenceAndHeadAnglesStayWithin30Degrees) {
  const Body body = human_model::build_body(BodyParams{Sex::kFemale, 1.0, 1.0});
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const Configuration c = seated(body, seed);
    EXPECT_DOUBLE_EQ(c.q[joint::kRightElbow], deg(-90));
    EXPECT_DOUBLE_EQ(c.q[joint::kLeftElbow], deg(-90));
    EXPECT_DOUBLE_EQ(c.q[joint::kRightHipX], deg(-90));
    EXPECT_DOUBLE_EQ(c.q[joint::kLeftHipX], deg(-90));
    EXPECT_DOUBLE_EQ(c.q[joint::kRightKnee], deg(80));
    EXPECT_DOUBLE_EQ(c.q[joint::kLeftKnee], deg(80));
    for (int j : {joint::kHeadX, joint::kHeadY, joint::kHeadZ}) {
      EXPECT_LE(std::abs(c.q[j]), deg(30));
    }
    EXPECT_EQ(c.q[joint::kNeck], 0.0);
    EXPECT_TRUE(c.base.orientation.isApprox(Eigen::Quaterniond::Identity()));
  }
}

TEST(SeatedPose, SameSeedGivesTheSamePoseAndOtherSeedsDiffer) {
  const Body body = human_model::build_body(BodyParams{});
  EXPECT_EQ(seated(body, 42).q, seated(body, 42).q);
  EXPECT_NE(seated(body, 42).q, seated(body, 43).q);
}

TEST(SeatedPose, ScaledLimitsClampTheElbowsAndTheHead) {
  const Body body = human_model::build_body(BodyParams{});
  const auto limits = human_model::scaled_limits(body, 0.5);
  std::mt19937_64 rng(9);
  const Configuration c = human_model::seated_wheelchair_pose(body, limits, rng);
  EXPECT_DOUBLE_EQ(c.q[joint::kRightElbow], deg(-64));  // -128 * 0.5
  EXPECT_LE(std::abs(c.q[joint::kHeadY]), deg(17));     // 34 * 0.5
  EXPECT_DOUBLE_EQ(c.q[joint::kRightHipX], deg(-90));   // legs are not scaled
}

TEST(SupinePose, LiesOnTheBackHeadTowardPlusYFaceUp) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  std::mt19937_64 rng(1);
  const Configuration c = human_model::supine_bed_pose(
      body, human_model::nominal_limits(body), human_model::bed_bathing_base_position(), rng);
  EXPECT_TRUE(c.base.position.isApprox(Eigen::Vector3d(-0.15, 0.2, 0.95)));
  const Eigen::Matrix3d r = c.base.orientation.toRotationMatrix();
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((r * -Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  Configuration straight = c;
  straight.q.setZero();
  Data data(body);
  human_model::forward_kinematics(body, data, straight);
  const Eigen::Vector3d head = human_model::landmark_position(body, data, Landmark::kHead);
  const Eigen::Vector3d mouth = human_model::landmark_position(body, data, Landmark::kMouth);
  EXPECT_NEAR(head.y() - 0.2, 0.1515 + 0.137, 1e-12);
  EXPECT_NEAR(mouth.z() - head.z(), 0.11, 1e-12);
}

TEST(SupinePose, EveryRevoluteJointIsPerturbedWithin0Point1RadAndClamped) {
  const Body body = human_model::build_body(BodyParams{Sex::kFemale, 1.0, 1.0});
  const auto limits = human_model::nominal_limits(body);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    const Configuration c = human_model::supine_bed_pose(
        body, limits, human_model::arm_manipulation_base_position(), rng);
    EXPECT_EQ(c.q[joint::kStomachFixed], 0.0);
    for (int j = 0; j < human_model::kNumJoints; ++j) {
      EXPECT_LE(std::abs(c.q[j]), 0.1 + 1e-12);
      EXPECT_GE(c.q[j], limits.lower[j]);
      EXPECT_LE(c.q[j], limits.upper[j]);
    }
    EXPECT_GE(c.q[joint::kRightShoulderX], deg(5));  // its lower limit is above -0.1 rad
    EXPECT_LE(c.q[joint::kLeftShoulderX], deg(-5));
  }
  std::mt19937_64 a(8), b(8);
  EXPECT_EQ(human_model::supine_bed_pose(body, limits, Eigen::Vector3d::Zero(), a).q,
            human_model::supine_bed_pose(body, limits, Eigen::Vector3d::Zero(), b).q);
}

TEST(SupinePose, ArmManipulationRaisesOnlyTheRightShoulderAndElbow) {
  const Body body = human_model::build_body(BodyParams{});
  Eigen::VectorXd q = Eigen::VectorXd::Constant(human_model::kNumJoints, 0.05);
  const Eigen::VectorXd before = q;
  human_model::raise_right_arm_for_manipulation(human_model::nominal_limits(body), q);
  EXPECT_DOUBLE_EQ(q[joint::kRightShoulderX], deg(60));
  EXPECT_DOUBLE_EQ(q[joint::kRightShoulderY], deg(-60));
  EXPECT_DOUBLE_EQ(q[joint::kRightElbow], 0.0);
  for (int j = 0; j < human_model::kNumJoints; ++j) {
    if (j != joint::kRightShoulderX && j != joint::kRightShoulderY && j != joint::kRightElbow) {
      EXPECT_EQ(q[j], before[j]);
    }
  }
}
