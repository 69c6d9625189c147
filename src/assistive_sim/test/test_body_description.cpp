#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assistive_sim/body_description.hpp"
#include "sample_urdf.hpp"

namespace assistive_sim {
namespace {

TEST(BodyDescription, ParsesLinksJointsAndShapesInTreeOrder) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  ASSERT_EQ(body.links.size(), 4u);
  ASSERT_EQ(body.joints.size(), 3u);
  EXPECT_EQ(body.links[0].name, "base");
  EXPECT_EQ(body.links[1].name, "link1");
  EXPECT_EQ(body.links[3].name, "tip");
  EXPECT_EQ(body.joints[0].type, JointType::kRevolute);
  EXPECT_TRUE(body.joints[0].has_limits);
  EXPECT_DOUBLE_EQ(body.joints[0].lower, -1.0);
  EXPECT_EQ(body.joints[1].type, JointType::kContinuous);
  EXPECT_FALSE(body.joints[1].has_limits);
  EXPECT_EQ(body.joints[2].type, JointType::kFixed);
  EXPECT_EQ(body.joints[2].parent_link, 2);
  EXPECT_EQ(body.links[1].collision[0].type, ShapeType::kCylinder);
  EXPECT_EQ(body.links[3].collision[0].type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(body.links[3].mass, 0.0);
  EXPECT_EQ(body.link_index("link2"), 2);
  EXPECT_EQ(body.joint_index("joint2"), 1);
}

TEST(BodyDescription, PrincipalInertiaReproducesTheUrdfTensor) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  const LinkDescription& link = body.links[1];
  Eigen::Matrix3d expected;
  expected << 0.002, 0.0005, 0, 0.0005, 0.01, 0, 0, 0, 0.011;
  const Eigen::Matrix3d r_inertial =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // The URDF tensor is given in the inertial frame; rebuild it from the principal form.
  const Eigen::Matrix3d in_link = link.com_frame.linear() * link.principal_inertia.asDiagonal() *
                                  link.com_frame.linear().transpose();
  EXPECT_TRUE(in_link.isApprox(r_inertial * expected * r_inertial.transpose(), 1e-9));
  EXPECT_NEAR(link.com_frame.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(link.com_frame.translation().isApprox(Eigen::Vector3d(0.1, 0, 0)));
}

TEST(BodyDescription, ForwardKinematicsMatchesHandComputedPose) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q(3);
  q << 0.25, -0.6, 0.0;
  link_poses(body, Eigen::Isometry3d::Identity(), q, poses);
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const Eigen::Matrix3d r1 = AngleAxisd(0.5 + 0.25, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d p1(0, 0, 0.1);
  const Eigen::Matrix3d r2 = r1 * AngleAxisd(0.4, Vector3d::UnitX()).toRotationMatrix() *
                             AngleAxisd(-0.6, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d p2 = p1 + r1 * Vector3d(0.2, 0, 0);
  const Vector3d tip = p2 + r2 * Vector3d(0, 0, 0.16);
  EXPECT_TRUE(poses[1].linear().isApprox(r1, 1e-12));
  EXPECT_TRUE(poses[2].translation().isApprox(p2, 1e-12));
  EXPECT_TRUE(poses[2].linear().isApprox(r2, 1e-12));
  EXPECT_TRUE(poses[3].translation().isApprox(tip, 1e-12));
}

TEST(BodyDescription, RejectsBadInputWithClearMessages) {
  EXPECT_THAT([] { parse_urdf("<robot"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("URDF")));
  const std::string mesh_urdf = R"(<robot name="m"><link name="a"><collision><geometry>
      <mesh filename="cube.obj"/></geometry></collision></link></robot>)";
  EXPECT_THAT([&] { parse_urdf(mesh_urdf); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("MeshLoader")));
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  EXPECT_THAT([&] { body.link_index("nope"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("'nope'")));
  std::vector<Eigen::Isometry3d> poses;
  EXPECT_THAT([&] { link_poses(body, Eigen::Isometry3d::Identity(), Eigen::VectorXd(2), poses); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("expected 3")));
}

TEST(BodyDescription, MeshCollisionBecomesOneConvexHull) {
  const std::string mesh_urdf = R"(<robot name="m"><link name="a"><collision><geometry>
      <mesh filename="cube.obj" scale="2 2 2"/></geometry></collision></link></robot>)";
  MeshLoader cube = [](const std::string& file, const Eigen::Vector3d& scale) {
    EXPECT_EQ(file, "cube.obj");
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 8; ++i) {
      points.push_back(scale.cwiseProduct(Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
    }
    points.push_back(scale.cwiseProduct(Eigen::Vector3d(0.5, 0.5, 0.5)));  // interior
    return points;
  };
  const BodyDescription body = parse_urdf(mesh_urdf, cube);
  const Shape& shape = body.links[0].collision[0];
  ASSERT_EQ(shape.type, ShapeType::kConvexHull);
  EXPECT_EQ(shape.hull->vertices.size(), 8u);
  EXPECT_EQ(shape.hull->num_faces, 6);
  EXPECT_NEAR(shape.bounding_radius(), std::sqrt(12.0), 1e-9);
}

TEST(BodyDescription, AttachedLinkIsWeldedAtTheOffset) {
  BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  LinkDescription tool;
  tool.name = "tool";
  tool.mass = 1.0;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = Eigen::Vector3d(0.1, 0, 0);
  attach_fixed_link(body, "tip", offset, tool, "tool_weld");
  std::vector<Eigen::Isometry3d> poses;
  link_poses(body, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4), poses);
  EXPECT_TRUE(poses[4].isApprox(poses[3] * offset, 1e-12));
}

}  // namespace
}  // namespace assistive_sim
