#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "human_model/body.hpp"
#include "human_model/shape_inertia.hpp"

namespace {

using human_model::Body;
using human_model::BodyParams;
using human_model::Capsule;
using human_model::Sex;

constexpr double kPi = 3.14159265358979323846;

Body body_of(Sex sex, double radius_scale = 1.0, double height_scale = 1.0) {
  return human_model::build_body(BodyParams{sex, radius_scale, height_scale});
}

struct ReferenceJoint {
  const char* name;
  char axis;  // '-' for the fixed joint
  double lower_deg, upper_deg;
};

// Reference section 3.2, transcribed independently of the builder.
const ReferenceJoint kReferenceJoints[human_model::kNumJoints] = {
    {"right_pecs_x", 'x', -10, 10},
    {"right_pecs_y", 'y', -10, 30},
    {"right_pecs_z", 'z', -35, 35},
    {"right_shoulder_x", 'y', 5, 198},
    {"right_shoulder_y", 'x', -188, 61},
    {"right_shoulder_z", 'z', -90, 90},
    {"right_elbow", 'x', -128, 0},
    {"right_forearm", 'z', -90, 90},
    {"right_wrist_x", 'x', -81, 90},
    {"right_wrist_y", 'y', -27, 47},
    {"left_pecs_x", 'x', -10, 10},
    {"left_pecs_y", 'y', -30, 10},
    {"left_pecs_z", 'z', -35, 35},
    {"left_shoulder_x", 'y', -198, -5},
    {"left_shoulder_y", 'x', -188, 61},
    {"left_shoulder_z", 'z', -90, 90},
    {"left_elbow", 'x', -128, 0},
    {"left_forearm", 'z', -90, 90},
    {"left_wrist_x", 'x', -81, 90},
    {"left_wrist_y", 'y', -47, 27},
    {"neck", 'x', -10, 20},
    {"head_x", 'x', -50, 50},
    {"head_y", 'y', -34, 34},
    {"head_z", 'z', -70, 70},
    {"stomach_fixed", '-', 0, 0},
    {"waist_x", 'x', -75, 30},
    {"waist_y", 'y', -30, 30},
    {"waist_z", 'z', -30, 30},
    {"right_hip_x", 'x', -127, 30},
    {"right_hip_y", 'y', -40, 45},
    {"right_hip_z", 'z', -45, 40},
    {"right_knee", 'x', 0, 130},
    {"right_ankle_x", 'x', -35, 38},
    {"right_ankle_y", 'y', -23, 24},
    {"right_ankle_z", 'z', -43, 35},
    {"left_hip_x", 'x', -127, 30},
    {"left_hip_y", 'y', -45, 40},
    {"left_hip_z", 'z', -40, 45},
    {"left_knee", 'x', 0, 130},
    {"left_ankle_x", 'x', -35, 38},
    {"left_ankle_y", 'y', -24, 23},
    {"left_ankle_z", 'z', -35, 43},
};

Eigen::Vector3d axis_of(char axis) {
  return axis == 'x'   ? Eigen::Vector3d::UnitX()
         : axis == 'y' ? Eigen::Vector3d::UnitY()
                       : Eigen::Vector3d::UnitZ();
}

double total_mass(const Body& body) {
  double mass = body.base.mass;
  for (const auto& link : body.links) mass += link.mass;
  return mass;
}

const Capsule& capsule_of(const Body& body, int link) {
  return std::get<Capsule>(body.links[link].shapes.front().geometry);
}

}  // namespace

TEST(Body, JointNamesAxesAndLimitsMatchTheReferenceTable) {
  for (Sex sex : {Sex::kMale, Sex::kFemale}) {
    const Body body = body_of(sex);
    ASSERT_EQ(body.joints.size(), 42u);
    ASSERT_EQ(body.links.size(), 42u);
    for (int j = 0; j < human_model::kNumJoints; ++j) {
      const ReferenceJoint& ref = kReferenceJoints[j];
      const auto& joint = body.joints[j];
      SCOPED_TRACE(ref.name);
      EXPECT_EQ(joint.name, ref.name);
      EXPECT_EQ(body.joint_index(ref.name), j);
      if (ref.axis == '-') {
        EXPECT_EQ(joint.type, human_model::JointType::kFixed);
        continue;
      }
      EXPECT_EQ(joint.type, human_model::JointType::kRevolute);
      EXPECT_TRUE(joint.axis.isApprox(axis_of(ref.axis)));
      EXPECT_NEAR(joint.lower, ref.lower_deg * kPi / 180, 1e-12);
      EXPECT_NEAR(joint.upper, ref.upper_deg * kPi / 180, 1e-12);
    }
  }
}

TEST(Body, TotalMassIsTheConfiguredMassSplitByTheReferenceFractions) {
  const Body male = body_of(Sex::kMale);
  const Body female = body_of(Sex::kFemale, 1.3, 0.8);  // scales do not change the mass
  EXPECT_NEAR(total_mass(male), 78.4, 1e-9);
  EXPECT_NEAR(male.total_mass, 78.4, 1e-12);
  EXPECT_NEAR(total_mass(female), 62.5, 1e-9);
  EXPECT_NEAR(male.link(human_model::link::kHead).mass, 0.07 * 78.4, 1e-12);
  EXPECT_NEAR(male.links[human_model::joint::kWaistY].mass, 0.13 * 78.4, 1e-12);
  EXPECT_NEAR(male.base.mass, 0.10 * 78.4, 1e-12);
  EXPECT_EQ(male.links[human_model::link::kStomach].mass, 0.0);
}

TEST(Body, MassSitsAtEveryLinkOriginWithItsShapesBoundingBoxInertia) {
  // human_creation.py: linkInertialFramePositions are all zero; PyBullet's inertia is the box
  // bounding the link's shape, and nothing for link 26, which has mass but no shape.
  const Body body = body_of(Sex::kMale);
  for (int i = human_model::kBaseLink; i < human_model::kNumJoints; ++i) {
    EXPECT_TRUE(body.link(i).com.isZero()) << body.link(i).name;
  }
  EXPECT_TRUE(body.links[human_model::joint::kWaistY].inertia.isZero());
  const auto& upperarm = body.link(human_model::link::kRightUpperArm);
  ASSERT_EQ(upperarm.shapes.size(), 1u);
  EXPECT_TRUE(upperarm.inertia.isApprox(
      human_model::bounding_box_inertia(upperarm.shapes.front(), upperarm.mass)));
}

TEST(Body, InertiaOfEveryMassiveLinkWithAShapeIsPhysical) {
  const Body body = body_of(Sex::kFemale);
  for (int i = human_model::kBaseLink; i < human_model::kNumJoints; ++i) {
    const auto& link = body.link(i);
    SCOPED_TRACE(link.name);
    if (link.mass == 0.0 || link.shapes.empty()) {
      EXPECT_TRUE(link.inertia.isZero());
      continue;
    }
    EXPECT_TRUE(link.inertia.isApprox(link.inertia.transpose()));
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.inertia).eigenvalues();
    EXPECT_GT(principal.minCoeff(), 0.0);
    EXPECT_LE(principal(2), principal(0) + principal(1) + 1e-15);  // triangle inequality
  }
}

TEST(Body, ParentsPrecedeChildrenAndJointsCarryNoRotation) {
  const Body body = body_of(Sex::kMale);
  for (int j = 0; j < human_model::kNumJoints; ++j) {
    EXPECT_LT(body.joints[j].parent, j) << body.joints[j].name;
  }
  EXPECT_EQ(body.joints[human_model::joint::kRightHipX].parent, human_model::link::kHips);
  EXPECT_EQ(body.joints[human_model::joint::kLeftHipX].parent, human_model::link::kHips);
  EXPECT_EQ(body.joints[human_model::joint::kRightShoulderX].parent, human_model::link::kRightPecs);
}

TEST(Body, DimensionsMatchTheReferenceTable) {
  const Body male = body_of(Sex::kMale);
  EXPECT_NEAR(capsule_of(male, human_model::link::kRightUpperArm).radius, 0.043, 1e-12);
  EXPECT_NEAR(capsule_of(male, human_model::link::kRightUpperArm).length, 0.279, 1e-12);
  EXPECT_NEAR(capsule_of(male, human_model::link::kRightForearm).length, 0.257, 1e-12);
  EXPECT_NEAR(male.joints[human_model::joint::kRightShoulderX].origin.x(), -0.179, 1e-12);
  EXPECT_NEAR(male.joints[human_model::joint::kLeftShoulderX].origin.x(), 0.179, 1e-12);
  EXPECT_NEAR(male.joints[human_model::joint::kRightWristX].origin.z(), -0.290, 1e-12);
  EXPECT_NEAR(male.joints[human_model::joint::kRightAnkleX].origin.z(), -0.428, 1e-12);
  EXPECT_NEAR(male.joints[human_model::joint::kHeadX].origin.z(), 0.137, 1e-12);
  const Body female = body_of(Sex::kFemale);
  EXPECT_NEAR(capsule_of(female, human_model::link::kRightUpperArm).radius, 0.0355, 1e-12);
  EXPECT_NEAR(female.joints[human_model::joint::kRightShoulderX].origin.x(), -0.159, 1e-12);
  EXPECT_NEAR(female.joints[human_model::joint::kRightWristX].origin.z(), -0.261, 1e-12);
  EXPECT_NEAR(female.joints[human_model::joint::kRightAnkleX].origin.z(), -0.3895, 1e-12);
  EXPECT_NEAR(female.joints[human_model::joint::kRightHipX].origin.x(), -0.092, 1e-12);
}

TEST(Body, RadiusScaleWidensLimbsAndHeightScaleLengthensThem) {
  const Body base = body_of(Sex::kMale);
  const Body wide = body_of(Sex::kMale, 1.5, 1.0);
  const Body tall = body_of(Sex::kMale, 1.0, 1.2);
  const int arm = human_model::link::kRightUpperArm;
  EXPECT_NEAR(capsule_of(wide, arm).radius, 1.5 * capsule_of(base, arm).radius, 1e-12);
  EXPECT_NEAR(capsule_of(wide, arm).length, capsule_of(base, arm).length, 1e-12);
  EXPECT_NEAR(capsule_of(tall, arm).length, 1.2 * capsule_of(base, arm).length, 1e-12);
  EXPECT_NEAR(tall.joints[human_model::joint::kNeck].origin.z(),
              1.2 * base.joints[human_model::joint::kNeck].origin.z(), 1e-12);
}

TEST(Body, LandmarksSitOnTheReferenceLinks) {
  const Body male = body_of(Sex::kMale);
  const Body female = body_of(Sex::kFemale);
  using human_model::Landmark;
  EXPECT_TRUE(male.landmark(Landmark::kMouth).offset.isApprox(Eigen::Vector3d(0, -0.11, 0.03)));
  EXPECT_TRUE(female.landmark(Landmark::kMouth).offset.isApprox(Eigen::Vector3d(0, -0.10, 0.03)));
  EXPECT_EQ(male.landmark(Landmark::kMouth).link, 23);
  EXPECT_EQ(male.landmark(Landmark::kHead).link, 23);
  EXPECT_EQ(male.landmark(Landmark::kStomach).link, 24);
  EXPECT_EQ(male.landmark(Landmark::kWaist).link, 27);
  EXPECT_EQ(male.landmark(Landmark::kRightShoulder).link, 5);
  EXPECT_EQ(male.landmark(Landmark::kRightElbow).link, 7);
  EXPECT_EQ(male.landmark(Landmark::kRightWrist).link, 9);
  EXPECT_EQ(male.landmark(Landmark::kChest).link, human_model::kBaseLink);
  for (int i = 0; i < human_model::kNumLandmarks; ++i) {
    EXPECT_EQ(static_cast<int>(male.landmarks[i].landmark), i);
  }
}

// Signed distance (m) from `point` (head link frame) to a vertical capsule shape of the head.
double capsule_distance(const human_model::Shape& shape, const Eigen::Vector3d& point) {
  const auto& capsule = std::get<human_model::Capsule>(shape.geometry);
  const Eigen::Vector3d local = shape.origin.inverse() * point;
  const double z = std::clamp(local.z(), -capsule.length / 2, capsule.length / 2);
  return (local - Eigen::Vector3d(0, 0, z)).norm() - capsule.radius;
}

TEST(Body, TheFaceIsThatOfTheReferenceHeadMeshWithTheMouthOnIt) {
  // Measured on BaseHeadMeshes_v5_{male,female}_cropped_reduced_compressed_vhacd.obj as
  // human_creation.py places them: the mouth landmark lies on the face (0-4 mm inside its hulls),
  // the chin 1.5-4 cm below it is within 6 mm of the mouth's plane, and the nose stands 1.2-1.6 cm
  // in front of it 2-6 cm above.
  for (Sex sex : {Sex::kMale, Sex::kFemale}) {
    const Body body = body_of(sex);
    const auto& shapes = body.link(human_model::link::kHead).shapes;
    ASSERT_EQ(shapes.size(), 3u);
    EXPECT_EQ(shapes[1].name, "face");
    EXPECT_EQ(shapes[2].name, "nose");
    const Eigen::Vector3d mouth = body.landmark(human_model::Landmark::kMouth).offset;
    const std::string name = human_model::to_string(sex);
    EXPECT_NEAR(capsule_distance(shapes[1], mouth), -0.002, 1e-9) << name;
    // The chin: 3 cm below the mouth and 6 mm behind its plane is inside the face.
    EXPECT_LT(capsule_distance(shapes[1], mouth + Eigen::Vector3d(0, 0.006, -0.03)), 0.0) << name;
    // The nose: 4 cm above the mouth it reaches 1.2 cm in front of the mouth's plane.
    EXPECT_LT(capsule_distance(shapes[2], mouth + Eigen::Vector3d(0, -0.012, 0.04)), 0.0) << name;
    EXPECT_GT(capsule_distance(shapes[2], mouth + Eigen::Vector3d(0, -0.017, 0.04)), 0.0) << name;
    // The face and the nose leave the head's mass and inertia to the ellipsoid's.
    EXPECT_TRUE(body.link(human_model::link::kHead)
                    .inertia.isApprox(human_model::bounding_box_inertia(
                        shapes[0], body.link(human_model::link::kHead).mass)))
        << name;
  }
}

TEST(Body, LinksAreFoundByNameAndUnknownNamesAreReported) {
  const Body body = body_of(Sex::kMale);
  EXPECT_EQ(body.link_index("chest"), human_model::kBaseLink);
  EXPECT_EQ(body.link_index("head"), human_model::link::kHead);
  EXPECT_EQ(body.link_index("hips"), human_model::link::kHips);
  EXPECT_EQ(body.link_index("right_upperarm"), human_model::link::kRightUpperArm);
  EXPECT_EQ(body.link_index("left_foot"), human_model::link::kLeftFoot);
  for (int i = 0; i < human_model::kNumJoints; ++i)
    EXPECT_EQ(body.link_index(body.links[i].name), i);
  EXPECT_THROW(body.joint_index("tail"), std::invalid_argument);
  EXPECT_THROW(body.link_index("tail"), std::invalid_argument);
}

TEST(Body, TorsoCapsulesLieAlongXAndFeetAlongYAsRotatedInTheReference) {
  const Body body = body_of(Sex::kMale);
  const auto axis_of_shape = [&](int link) {
    const Eigen::Isometry3d& origin = body.link(link).shapes.front().origin;
    EXPECT_TRUE(origin.linear().isUnitary(1e-15));
    EXPECT_DOUBLE_EQ(origin.linear().determinant(), 1.0);
    return Eigen::Vector3d(origin.linear() * Eigen::Vector3d::UnitZ());
  };
  const Eigen::Matrix3d euler_y = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).matrix();
  EXPECT_TRUE(body.base.shapes.front().origin.linear().isApprox(euler_y, 1e-15));
  for (int link : {human_model::kBaseLink, human_model::link::kRightPecs,
                   human_model::link::kStomach, human_model::link::kHips}) {
    EXPECT_TRUE(axis_of_shape(link).cwiseAbs().isApprox(Eigen::Vector3d::UnitX())) << link;
  }
  EXPECT_TRUE(
      axis_of_shape(human_model::link::kRightFoot).cwiseAbs().isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(axis_of_shape(human_model::link::kRightShin).isApprox(Eigen::Vector3d::UnitZ()));
}
