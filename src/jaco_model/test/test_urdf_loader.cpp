#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "jaco_model/urdf_loader.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::JointType;
using jaco_model::Model;
using jaco_model::test_support::jaco;
using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(UrdfLoader, JacoHasTheReferenceJointsInPybulletOrder) {
  const Model& model = jaco();
  const std::vector<std::string> names = {"joint_base",
                                          "joint_1",
                                          "joint_2",
                                          "joint_3",
                                          "joint_4",
                                          "joint_5",
                                          "joint_6",
                                          "joint_7",
                                          "joint_end_effector",
                                          "joint_finger_1",
                                          "joint_finger_tip_1",
                                          "joint_finger_2",
                                          "joint_finger_tip_2",
                                          "joint_finger_3",
                                          "joint_finger_tip_3"};
  ASSERT_EQ(model.joints.size(), names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_EQ(model.joints[j].name, "j2s7s300_" + names[j]);
    EXPECT_EQ(model.joints[j].child_link, static_cast<int>(j) + 1);
  }
  EXPECT_EQ(model.name, "j2s7s300");
  EXPECT_EQ(model.nq, 10);
  EXPECT_EQ(model.link_count(), 16);
  EXPECT_EQ(model.links[0].name, "root");
  EXPECT_EQ(model.links[9].name, "j2s7s300_end_effector");  // PyBullet link 8
}

TEST(UrdfLoader, JacoJointTypesAndLimitsMatchTheReference) {
  const Model& model = jaco();
  const double two_pi = 6.28319;
  struct Expected {
    const char* name;
    JointType type;
    double lower, upper;
  };
  const Expected arm[] = {
      {"j2s7s300_joint_1", JointType::kContinuous, -two_pi, two_pi},
      {"j2s7s300_joint_2", JointType::kRevolute, 47 * M_PI / 180, 313 * M_PI / 180},
      {"j2s7s300_joint_3", JointType::kContinuous, -two_pi, two_pi},
      {"j2s7s300_joint_4", JointType::kRevolute, 30 * M_PI / 180, 330 * M_PI / 180},
      {"j2s7s300_joint_5", JointType::kContinuous, -two_pi, two_pi},
      {"j2s7s300_joint_6", JointType::kRevolute, 65 * M_PI / 180, 295 * M_PI / 180},
      {"j2s7s300_joint_7", JointType::kContinuous, -two_pi, two_pi},
      {"j2s7s300_joint_finger_1", JointType::kRevolute, 0.0, 2.0},
      {"j2s7s300_joint_finger_2", JointType::kRevolute, 0.0, 2.0},
      {"j2s7s300_joint_finger_3", JointType::kRevolute, 0.0, 2.0}};
  for (int i = 0; i < 10; ++i) {
    const jaco_model::Joint& joint = model.joints[model.joint_id(arm[i].name)];
    SCOPED_TRACE(arm[i].name);
    EXPECT_EQ(joint.type, arm[i].type);
    EXPECT_EQ(joint.q_index, i);
    EXPECT_EQ(model.q_joints[i], model.joint_id(arm[i].name));
    EXPECT_NEAR(joint.lower, arm[i].lower, 1e-5);
    EXPECT_NEAR(joint.upper, arm[i].upper, 1e-5);
    EXPECT_NEAR(model.lower_limits[i], arm[i].lower, 1e-5);
    EXPECT_NEAR(model.upper_limits[i], arm[i].upper, 1e-5);
    EXPECT_TRUE(joint.axis.isApprox(Eigen::Vector3d::UnitZ()));
  }
}

TEST(UrdfLoader, JacoLinkMassesMatchTheReference) {
  const Model& model = jaco();
  const std::pair<const char*, double> masses[] = {{"root", 1.0},
                                                   {"j2s7s300_link_base", 0.46784},
                                                   {"j2s7s300_link_1", 0.7477},
                                                   {"j2s7s300_link_2", 0.8447},
                                                   {"j2s7s300_link_3", 0.8447},
                                                   {"j2s7s300_link_4", 0.6763},
                                                   {"j2s7s300_link_5", 0.463},
                                                   {"j2s7s300_link_6", 0.463},
                                                   {"j2s7s300_link_7", 0.99},
                                                   {"j2s7s300_end_effector", 0.001},
                                                   {"j2s7s300_link_finger_2", 0.01},
                                                   {"j2s7s300_link_finger_tip_3", 0.01}};
  for (const auto& [name, mass] : masses) {
    const jaco_model::Inertial& inertial = model.links[model.link_id(name)].inertial;
    EXPECT_DOUBLE_EQ(inertial.mass, mass) << name;
    // A physical inertia: positive definite and obeying the triangle inequality.
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertial.inertia).eigenvalues();
    EXPECT_GT(principal.minCoeff(), 0.0) << name;
    EXPECT_LE(principal.maxCoeff(), principal.sum() - principal.maxCoeff() + 1e-12) << name;
  }
}

TEST(UrdfLoader, JacoMeshesResolveToExistingFilesAndTheBaseHasNoCollision) {
  const Model& model = jaco();
  int meshes = 0;
  for (const jaco_model::Link& link : model.links) {
    for (const auto* list : {&link.visuals, &link.collisions}) {
      for (const jaco_model::Geometry& geometry : *list) {
        EXPECT_EQ(geometry.shape, jaco_model::Geometry::Shape::kMesh);
        EXPECT_TRUE(std::filesystem::path(geometry.mesh_path).is_absolute()) << geometry.mesh_path;
        EXPECT_TRUE(std::filesystem::is_regular_file(geometry.mesh_path)) << geometry.mesh_path;
        ++meshes;
      }
    }
  }
  EXPECT_EQ(meshes, 14 * 2 - 1);  // 14 links with geometry; the base only visual
  EXPECT_TRUE(model.links[model.link_id("j2s7s300_link_base")].collisions.empty());
  EXPECT_TRUE(model.links[model.link_id("j2s7s300_end_effector")].visuals.empty());
}

TEST(UrdfLoader, SupportListsTheMovableJointsFromTheRoot) {
  const Model& model = jaco();
  const std::vector<int> arm = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(model.links[model.link_id("j2s7s300_end_effector")].support, arm);
  std::vector<int> finger = arm;
  finger.push_back(model.joint_id("j2s7s300_joint_finger_2"));
  EXPECT_EQ(model.links[model.link_id("j2s7s300_link_finger_tip_2")].support, finger);
  EXPECT_TRUE(model.links[model.link_id("j2s7s300_link_base")].support.empty());
}

TEST(UrdfLoader, TextThatIsNotUrdfNamesTheFileAndTheProblem) {
  const jaco_model::test_support::TemporaryPath file("broken.urdf");
  const std::string& path = file.str();
  std::ofstream(path) << "<robot name='r'><link";
  EXPECT_THAT([&] { jaco_model::load_model(path); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr(path), HasSubstr("does not parse"))));
  EXPECT_THAT([] { jaco_model::load_model_from_string("<robot name='r'/>", "empty.urdf", "."); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("empty.urdf")));
}

TEST(UrdfLoader, MissingFileNamesTheFile) {
  EXPECT_THAT([] { jaco_model::load_model("/nonexistent/robot.urdf"); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("/nonexistent/robot.urdf"), HasSubstr("cannot open"))));
}

TEST(UrdfLoader, MissingMeshNamesTheFileTheLinkAndTheMesh) {
  const char* urdf = R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="meshes/nowhere.obj"/></geometry></visual></link></robot>)";
  EXPECT_THAT([&] { jaco_model::load_model_from_string(urdf, "robot_with_hole.urdf", "/tmp"); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("robot_with_hole.urdf"), HasSubstr("link 'a'"),
                                 HasSubstr("meshes/nowhere.obj"), HasSubstr("not found"))));
}

TEST(UrdfLoader, UnsupportedJointTypeAndReversedLimitsAreRejected) {
  const char* prismatic = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)";
  EXPECT_THAT([&] { jaco_model::load_model_from_string(prismatic, "slider.urdf", "."); },
              ThrowsMessage<std::invalid_argument>(testing::AllOf(
                  HasSubstr("slider.urdf"), HasSubstr("joint 'slide'"), HasSubstr("unsupported"))));
  const char* reversed = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="hinge" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/></joint></robot>)";
  EXPECT_THAT([&] { jaco_model::load_model_from_string(reversed, "hinge.urdf", "."); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("joint 'hinge'"), HasSubstr("above upper"))));
}

TEST(UrdfLoader, UnknownLinkNameNamesTheModelFileAndTheName) {
  EXPECT_THAT([] { jaco().link_id("j2s7s300_link_8"); },
              ThrowsMessage<std::invalid_argument>(testing::AllOf(
                  HasSubstr("j2s7s300.urdf"), HasSubstr("unknown link 'j2s7s300_link_8'"),
                  HasSubstr("j2s7s300_link_7"))));
  EXPECT_THAT([] { jaco().frame_id("fork_mount"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown frame 'fork_mount'")));
}

TEST(UrdfLoader, ContinuousJointWithoutLimitsGetsTwoPiLimits) {
  const char* urdf = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="spin" type="continuous"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 2"/></joint></robot>)";
  const Model model = jaco_model::load_model_from_string(urdf, "spin.urdf", ".");
  EXPECT_DOUBLE_EQ(model.lower_limits[0], -2 * M_PI);
  EXPECT_DOUBLE_EQ(model.upper_limits[0], 2 * M_PI);
  EXPECT_TRUE(model.joints[0].axis.isApprox(Eigen::Vector3d::UnitZ()));
}

}  // namespace
