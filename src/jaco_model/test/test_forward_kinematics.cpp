#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "jaco_model/forward_kinematics.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::Data;
using jaco_model::Model;
using jaco_model::test_support::jaco;
using testing::HasSubstr;
using testing::ThrowsMessage;

// Translation then URDF roll-pitch-yaw (fixed axes x, y, z), written out by hand.
Eigen::Isometry3d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translate(Eigen::Vector3d(x, y, z));
  out.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  out.rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  out.rotate(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return out;
}

Eigen::Isometry3d about_z(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

// End effector of the j2s7s300 composed from the joint table of reference §4.1.
Eigen::Isometry3d end_effector_by_hand(const Eigen::VectorXd& q) {
  const double pi = M_PI;
  return origin(0, 0, 0.15675, 0, pi, 0) * about_z(q[0]) *
         origin(0, 0.0016, -0.11875, -pi / 2, 0, pi) * about_z(q[1]) *
         origin(0, -0.205, 0, -pi / 2, 0, 0) * about_z(q[2]) * origin(0, 0, -0.205, pi / 2, 0, pi) *
         about_z(q[3]) * origin(0, 0.2073, -0.0114, -pi / 2, 0, pi) * about_z(q[4]) *
         origin(0, 0, -0.10375, pi / 2, 0, pi) * about_z(q[5]) *
         origin(0, 0.10375, 0, -pi / 2, 0, pi) * about_z(q[6]) * origin(0, 0, -0.16, pi, 0, 0);
}

Eigen::VectorXd jaco_q(std::initializer_list<double> arm, double fingers = 0.0) {
  Eigen::VectorXd q = Eigen::VectorXd::Constant(10, fingers);
  int i = 0;
  for (double value : arm) q[i++] = value;
  return q;
}

TEST(ForwardKinematics, EndEffectorMatchesTransformsComposedByHand) {
  const Model& model = jaco();
  Data data(model);
  const int end_effector = model.frame_id("j2s7s300_end_effector");
  for (const Eigen::VectorXd& q :
       {jaco_q({0, 0, 0, 0, 0, 0, 0}), jaco_q({0, M_PI, 0, M_PI, 0, M_PI, 0}),
        jaco_q({0.5, 1.5, -0.3, 2.0, 0.7, 3.0, -1.0}, 0.4),
        jaco_q({-2.0, 4.0, 1.2, 5.0, -0.4, 1.5, 2.5}, 1.3)}) {
    jaco_model::forward_kinematics(model, data, q);
    const Eigen::Isometry3d expected = end_effector_by_hand(q);
    const Eigen::Isometry3d& actual = jaco_model::frame_pose(model, data, end_effector);
    EXPECT_TRUE(actual.matrix().isApprox(expected.matrix(), 1e-9)) << q.transpose();
  }
}

TEST(ForwardKinematics, ZeroConfigurationLinkOriginsMatchTheUrdfOrigins) {
  const Model& model = jaco();
  Data data(model);
  jaco_model::forward_kinematics(model, data, Eigen::VectorXd::Zero(model.nq));
  const double pi = M_PI;
  const Eigen::Isometry3d link_1 = origin(0, 0, 0.15675, 0, pi, 0);
  const Eigen::Isometry3d link_2 = link_1 * origin(0, 0.0016, -0.11875, -pi / 2, 0, pi);
  const Eigen::Isometry3d link_3 = link_2 * origin(0, -0.205, 0, -pi / 2, 0, 0);
  EXPECT_TRUE(data.link_poses[model.link_id("j2s7s300_link_1")].isApprox(link_1, 1e-9));
  EXPECT_TRUE(data.link_poses[model.link_id("j2s7s300_link_2")].isApprox(link_2, 1e-9));
  EXPECT_TRUE(data.link_poses[model.link_id("j2s7s300_link_3")].isApprox(link_3, 1e-9));
  const Eigen::Isometry3d link_7 = data.link_poses[model.link_id("j2s7s300_link_7")];
  const Eigen::Isometry3d finger_1 =
      link_7 * origin(0.00279, 0.03126, -0.11467, -pi / 2, 0.6493, 1.3596);
  EXPECT_TRUE(data.link_poses[model.link_id("j2s7s300_link_finger_1")].isApprox(finger_1, 1e-9));
  EXPECT_TRUE(data.link_poses[model.link_id("j2s7s300_link_finger_tip_1")].isApprox(
      finger_1 * origin(0.044, -0.003, 0, 0, 0, 0), 1e-9));
}

TEST(ForwardKinematics, CandlePoseStacksTheLinkLengthsVertically) {
  const Model& model = jaco();
  Data data(model);
  jaco_model::forward_kinematics(model, data, jaco_q({0, M_PI, 0, M_PI, 0, M_PI, 0}));
  // 0.15675 + 0.11875 + 0.205 + 0.205 + 0.2073 + 0.10375 + 0.10375 + 0.16 up; the only sideways
  // offsets are joint 2's 0.0016 and joint 5's -0.0114, both along y.
  const Eigen::Vector3d tip =
      jaco_model::frame_pose(model, data, model.frame_id("j2s7s300_end_effector")).translation();
  EXPECT_NEAR(tip.x(), 0.0, 1e-12);
  EXPECT_NEAR(tip.y(), 0.0016 - 0.0114, 1e-12);
  EXPECT_NEAR(tip.z(), 1.2603, 1e-12);
}

TEST(ForwardKinematics, PlanarSampleMatchesClosedForm) {
  const Model model = jaco_model::sample::planar_3dof();
  Data data(model);
  const Eigen::Vector3d q(0.3, -1.1, 2.0);
  jaco_model::forward_kinematics(model, data, q);
  const double a = q[0], b = q[0] + q[1], c = q[0] + q[1] + q[2];
  const Eigen::Isometry3d& tip = jaco_model::frame_pose(model, data, model.frame_id("tip"));
  EXPECT_NEAR(tip.translation().x(), std::cos(a) + 0.5 * std::cos(b) + 0.25 * std::cos(c), 1e-12);
  EXPECT_NEAR(tip.translation().y(), std::sin(a) + 0.5 * std::sin(b) + 0.25 * std::sin(c), 1e-12);
  EXPECT_NEAR(tip.translation().z(), 0.0, 1e-12);
  EXPECT_NEAR(jaco_model::test_support::rotation_angle(tip.linear(), Eigen::Matrix3d::Identity()),
              std::abs(std::remainder(c, 2 * M_PI)), 1e-12);
}

TEST(ForwardKinematics, ToolFramesFollowTheEndEffector) {
  const Model& model = jaco();
  Data data(model);
  jaco_model::forward_kinematics(model, data, jaco_q({0.5, 1.5, -0.3, 2.0, 0.7, 3.0, -1.0}));
  const Eigen::Isometry3d& end_effector =
      jaco_model::frame_pose(model, data, model.frame_id("j2s7s300_end_effector"));
  const jaco_model::jaco::ToolMount& spoon =
      jaco_model::jaco::tool_mount(jaco_model::jaco::Tool::kSpoon);
  EXPECT_TRUE(jaco_model::frame_pose(model, data, model.frame_id("spoon_mount"))
                  .isApprox(end_effector * spoon.placement(), 1e-12));
}

TEST(ForwardKinematics, BadConfigurationNamesExpectedAndGotSizes) {
  const Model& model = jaco();
  Data data(model);
  EXPECT_THAT([&] { jaco_model::forward_kinematics(model, data, Eigen::VectorXd::Zero(7)); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("expected 10"), HasSubstr("got 7"))));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10);
  q[3] = std::nan("");
  EXPECT_THAT([&] { jaco_model::forward_kinematics(model, data, q); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("NaN")));
}

TEST(ForwardKinematics, FramePoseBeforeForwardKinematicsIsMisuse) {
  const Model& model = jaco();
  const Data data(model);
  EXPECT_THROW(jaco_model::frame_pose(model, data, 0), std::logic_error);
  EXPECT_THROW(jaco_model::frame_pose(model, data, model.frame_count()), std::invalid_argument);
}

TEST(ForwardKinematics, DataOfAnotherModelIsMisuse) {
  const Model planar = jaco_model::sample::planar_3dof();
  Data planar_data(planar);
  EXPECT_THROW(jaco_model::forward_kinematics(jaco(), planar_data, Eigen::VectorXd::Zero(10)),
               std::logic_error);
}

}  // namespace
