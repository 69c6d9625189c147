#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <map>
#include <random>

#include "human_model/body.hpp"
#include "human_model/kinematics.hpp"
#include "human_model/urdf_export.hpp"

namespace {

using human_model::Body;
using human_model::BodyParams;
using human_model::Configuration;
using human_model::Data;
using human_model::Landmark;
using human_model::Sex;
using testing::HasSubstr;
using testing::ThrowsMessage;

Eigen::VectorXd random_q(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  Eigen::VectorXd q(human_model::kNumJoints);
  for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
  return q;
}

Configuration random_configuration(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration c;
  c.base.position = Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.base.orientation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  c.q = random_q(rng);
  return c;
}

/// World link poses from the parsed URDF tree, an implementation independent of the builder.
std::map<std::string, Eigen::Isometry3d> urdf_link_poses(const urdf::ModelInterface& model,
                                                         const Body& body, const Configuration& c) {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> visit =
      [&](const urdf::Link& link, const Eigen::Isometry3d& pose) {
        poses[link.name] = pose;
        for (const auto& joint : link.child_joints) {
          const auto& o = joint->parent_to_joint_origin_transform;
          Eigen::Isometry3d child =
              pose * Eigen::Translation3d(o.position.x, o.position.y, o.position.z);
          child.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
          if (joint->type == urdf::Joint::REVOLUTE) {
            const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
            child.rotate(Eigen::AngleAxisd(c.q[body.joint_index(joint->name)], axis));
          }
          visit(*model.getLink(joint->child_link_name), child);
        }
      };
  visit(*model.getRoot(), c.base.transform());
  return poses;
}

}  // namespace

TEST(Kinematics, MatchesForwardKinematicsOfTheParsedUrdf) {
  const Body body = human_model::build_body(BodyParams{Sex::kFemale, 1.1, 1.05});
  const auto model = urdf::parseURDF(human_model::to_urdf(body));
  ASSERT_TRUE(model);
  Data data(body);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration c = random_configuration(rng);
    human_model::forward_kinematics(body, data, c);
    const auto expected = urdf_link_poses(*model, body, c);
    EXPECT_TRUE(data.frame(human_model::kBaseLink).isApprox(expected.at("chest"), 1e-12));
    for (int i = 0; i < human_model::kNumJoints; ++i) {
      EXPECT_TRUE(data.frame(i).isApprox(expected.at(body.links[i].name), 1e-9))
          << body.links[i].name;
    }
  }
}

TEST(Kinematics, ZeroPoseStandsUprightWithHandComputedLandmarks) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  Data data(body);
  Configuration c;
  c.base.position = Eigen::Vector3d(0, 0, 1.2455);  // human_creation.py standing chest height
  human_model::forward_kinematics(body, data, c);
  const auto at = [&](Landmark l) { return human_model::landmark_position(body, data, l); };
  EXPECT_TRUE(at(Landmark::kHead).isApprox(Eigen::Vector3d(0, 0, 1.2455 + 0.1515 + 0.137)));
  EXPECT_TRUE(at(Landmark::kMouth).isApprox(Eigen::Vector3d(0, -0.11, 1.564)));
  EXPECT_TRUE(at(Landmark::kRightShoulder).isApprox(Eigen::Vector3d(-0.179, 0, 1.387)));
  EXPECT_TRUE(at(Landmark::kRightElbow).isApprox(Eigen::Vector3d(-0.179, 0, 1.108)));
  EXPECT_TRUE(at(Landmark::kRightWrist).isApprox(Eigen::Vector3d(-0.179, 0, 0.818)));
  EXPECT_TRUE(at(Landmark::kStomach).isApprox(Eigen::Vector3d(0, 0, 1.0895)));
  EXPECT_TRUE(at(Landmark::kWaist).isApprox(Eigen::Vector3d(0, 0, 1.00825)));
  // Ankle: hips - 0.08125 - 0.424 - 0.428; the foot capsule (centre 0.025 lower, radius 0.05) then
  // touches z = 0.
  EXPECT_NEAR(data.frame(human_model::link::kRightFoot).translation().z(), 0.075, 1e-12);
}

TEST(Kinematics, JointRotationsFollowTheirAxes) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  Data data(body);
  Configuration c;
  c.q[human_model::joint::kRightElbow] = -3.14159265358979323846 / 2;
  human_model::forward_kinematics(body, data, c);
  // Elbow -90 deg about x turns the forearm from -z to -y (forward, the face side).
  const Eigen::Vector3d elbow = human_model::landmark_position(body, data, Landmark::kRightElbow);
  const Eigen::Vector3d wrist = human_model::landmark_position(body, data, Landmark::kRightWrist);
  EXPECT_TRUE((wrist - elbow).isApprox(Eigen::Vector3d(0, -0.290, 0), 1e-12));
}

TEST(Kinematics, SegmentLengthsDoNotDependOnTheConfiguration) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  Data data(body);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    human_model::forward_kinematics(body, data, random_configuration(rng));
    const auto at = [&](Landmark l) { return human_model::landmark_position(body, data, l); };
    EXPECT_NEAR((at(Landmark::kRightElbow) - at(Landmark::kRightShoulder)).norm(), 0.279, 1e-12);
    EXPECT_NEAR((at(Landmark::kRightWrist) - at(Landmark::kRightElbow)).norm(), 0.290, 1e-12);
    EXPECT_NEAR((at(Landmark::kMouth) - at(Landmark::kHead)).norm(), std::hypot(0.11, 0.03), 1e-12);
    EXPECT_NEAR((at(Landmark::kWaist) - at(Landmark::kStomach)).norm(), 0.08125, 1e-12);
  }
}

TEST(Kinematics, BathingTargetsMoveWithTheirLinks) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  Data data(body);
  std::mt19937_64 rng(5);
  const Configuration c = random_configuration(rng);
  human_model::forward_kinematics(body, data, c);
  std::vector<Eigen::Vector3d> world;
  human_model::bathing_targets_world(body, data, world);
  ASSERT_EQ(world.size(), body.bathing_targets.size());
  for (size_t i = 0; i < world.size(); ++i) {
    const auto& target = body.bathing_targets[i];
    EXPECT_TRUE((data.frame(target.link).inverse() * world[i]).isApprox(target.position, 1e-9));
  }
}

TEST(Kinematics, ReadingFramesBeforeForwardKinematicsIsAnError) {
  const Body body = human_model::build_body(BodyParams{});
  const Data data(body);
  EXPECT_THROW(data.frame(0), std::logic_error);
  EXPECT_THROW(human_model::landmark_position(body, data, Landmark::kMouth), std::logic_error);
}

TEST(Kinematics, WrongSizeJointVectorNamesBothSizes) {
  const Body body = human_model::build_body(BodyParams{});
  Data data(body);
  Configuration c;
  c.q = Eigen::VectorXd::Zero(41);
  EXPECT_THAT([&] { human_model::forward_kinematics(body, data, c); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("expected 42 (kNumJoints), got 41")));
}
