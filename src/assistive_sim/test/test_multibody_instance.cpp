#include <gtest/gtest.h>

#include <random>

#include "assistive_sim/multibody_instance.hpp"
#include "assistive_sim/props.hpp"
#include "assistive_sim/static_body.hpp"
#include "sample_urdf.hpp"

namespace assistive_sim {
namespace {

const std::vector<int> kArmJoints = {0, 1};

std::string one_hinge_urdf(double mass, double com_x, double izz) {
  return R"(<robot name="hinge"><link name="base"/>
  <link name="arm"><inertial><origin xyz=")" +
         std::to_string(com_x) + R"( 0 0"/><mass value=")" + std::to_string(mass) +
         R"("/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz=")" +
         std::to_string(izz) + R"("/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint></robot>)";
}

TEST(MultiBodyInstance, LinkPosesMatchForwardKinematicsForRandomConfigurations) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyOptions options;
  options.base_pose.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  options.base_pose.linear() = Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MultiBodyInstance instance(world, body, shapes, options);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> expected;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(2);
    q << angle(rng), 3 * angle(rng);
    instance.reset_joints(kArmJoints, q);
    Eigen::VectorXd full = Eigen::VectorXd::Zero(3);
    full.head(2) = q;
    link_poses(body, options.base_pose, full, expected);
    for (int l = 0; l < 4; ++l) {
      const Eigen::Isometry3d got = instance.link_pose(l);
      EXPECT_LT((got.translation() - expected[l].translation()).norm(), 1e-5) << "link " << l;
      EXPECT_LT((got.linear() - expected[l].linear()).norm(), 1e-5) << "link " << l;
    }
  }
}

TEST(MultiBodyInstance, AWeldedJointHoldsItsAngleWithoutADegreeOfFreedom) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyOptions options;
  options.base_pose.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  MultiBodyInstance free_arm(world, body, shapes, options);
  options.welded_joints = {{1, 0.7}};
  MultiBodyInstance welded(world, body, shapes, options);
  EXPECT_EQ(free_arm.multibody().getNumDofs() - 1, welded.multibody().getNumDofs());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(2);
    q << angle(rng), angle(rng);
    welded.reset_joints(kArmJoints, q);  // the welded joint keeps its angle
    EXPECT_DOUBLE_EQ(welded.joint_position(1), 0.7);
    EXPECT_EQ(welded.joint_velocity(1), 0.0);
    q[1] = 0.7;
    free_arm.reset_joints(kArmJoints, q);
    for (int l = 0; l < 4; ++l) {
      const Eigen::Isometry3d a = welded.link_pose(l), b = free_arm.link_pose(l);
      EXPECT_LT((a.translation() - b.translation()).norm(), 1e-5) << "link " << l;
      EXPECT_LT((a.linear() - b.linear()).norm(), 1e-5) << "link " << l;
    }
  }
  EXPECT_THROW(welded.set_position_targets({1}, Eigen::VectorXd::Zero(1), 0.05, 1.0),
               std::invalid_argument);
}

TEST(MultiBodyInstance, OnlyRevoluteJointsAtFiniteAnglesCanBeWelded) {
  const BodyDescription body = parse_urdf(test::three_link_arm_urdf());
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  for (const std::pair<int, double>& weld :
       {std::pair<int, double>{2, 0.0}, {1, std::nan("")}, {5, 0.0}, {-1, 0.0}}) {
    MultiBodyOptions options;
    options.welded_joints = {weld};
    EXPECT_THROW(MultiBodyInstance(world, body, shapes, options), std::invalid_argument)
        << "joint " << weld.first;
  }
}

TEST(MultiBodyInstance, PositionMotorClosesFractionKpOfTheErrorPerStep) {
  const BodyDescription body = parse_urdf(one_hinge_urdf(1.0, 0.0, 0.01));
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyInstance instance(world, body, shapes, MultiBodyOptions{});
  const double kp = 0.025;
  Eigen::VectorXd target(1);
  target << 0.5;
  instance.set_position_targets({0}, target, kp, 1000.0);
  double q = 0.0;
  for (int step = 0; step < 5; ++step) {
    world.step();
    const double expected = q + kp * (0.5 - q);
    EXPECT_NEAR(instance.joint_position(0), expected, 2e-5) << "step " << step;
    q = instance.joint_position(0);
  }
}

TEST(MultiBodyInstance, PositionMotorImpulseIsBoundedByForceTimesTimeStep) {
  const double mass = 2.0, com_x = 0.3, izz = 0.02;
  const BodyDescription body = parse_urdf(one_hinge_urdf(mass, com_x, izz));
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyOptions options;
  options.angular_damping = 0.0;
  options.linear_damping = 0.0;
  MultiBodyInstance instance(world, body, shapes, options);
  const double force = 0.5;
  Eigen::VectorXd target(1);
  target << 1.5;
  instance.set_position_targets({0}, target, 1.0, force);
  world.step();
  const double inertia = izz + mass * com_x * com_x;
  EXPECT_NEAR(instance.joint_velocity(0), force * 0.02 / inertia, 1e-4);
}

TEST(MultiBodyInstance, PositionTargetsAreClampedToTheJointLimits) {
  const BodyDescription body = parse_urdf(one_hinge_urdf(1.0, 0.0, 0.01));
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyInstance instance(world, body, shapes, MultiBodyOptions{});
  Eigen::VectorXd target(1);
  target << 10.0;  // beyond the upper limit 2
  instance.set_position_targets({0}, target, 0.5, 1000.0);
  world.step();
  EXPECT_NEAR(instance.joint_position(0), 0.5 * 2.0, 1e-4);
}

TEST(MultiBodyInstance, OnlyBodiesWithAGravityOverrideFall) {
  const std::string slider = R"(<robot name="slider"><link name="base"/>
  <link name="block"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="z" type="prismatic"><parent link="base"/><child link="block"/>
    <axis xyz="0 0 1"/><limit lower="-100" upper="100" effort="1" velocity="1"/></joint></robot>)";
  const BodyDescription body = parse_urdf(slider);
  World world{WorldConfig{}};
  const BulletShapes shapes(body, true);
  MultiBodyOptions options;
  options.linear_damping = 0.0;
  options.angular_damping = 0.0;
  MultiBodyInstance falling(world, body, shapes, options);
  MultiBodyInstance weightless(world, body, shapes, options);
  world.set_gravity(&falling.multibody(), Eigen::Vector3d(0, 0, -9.81));
  const int steps = 50;
  for (int i = 0; i < steps; ++i) world.step();
  // Semi-implicit Euler: z_n = -g dt^2 n (n + 1) / 2.
  EXPECT_NEAR(falling.joint_position(0), -9.81 * 0.02 * 0.02 * steps * (steps + 1) / 2, 1e-3);
  EXPECT_NEAR(weightless.joint_position(0), 0.0, 1e-9);
}

TEST(MultiBodyInstance, FoodRestsOnTheSpoonFloorInsteadOfSinkingIntoIt) {
  // Feeding's spoon (a compound: floor box, eight wall panels, handle) in its bowl frame, placed
  // where the Feeding start pose holds it, and one food sphere dropped 0.5 mm onto the floor's
  // middle. Bullet's default (GJK) sphere-box contacts let it sink to 0.7-1.8 mm above the face
  // (centre), i.e. more than 3 mm into the floor; at rest it must stay within 1 mm of r = 5 mm.
  LinkDescription spoon = props::spoon();
  for (Shape& shape : spoon.collision)
    shape.origin = props::spoon_bowl_frame().inverse() * shape.origin;
  const BodyDescription spoon_body = props::single_link_body("spoon", spoon);
  const BodyDescription food_body = props::single_link_body("food", props::particle(0.005, 0.001));
  World world{WorldConfig{}};
  const BulletShapes spoon_shapes(spoon_body, false);
  const BulletShapes food_shapes(food_body, true);
  ASSERT_EQ(spoon_shapes.link(0)->getShapeType(), COMPOUND_SHAPE_PROXYTYPE);
  Eigen::Isometry3d floor_centre = Eigen::Isometry3d::Identity();
  floor_centre.translation() = Eigen::Vector3d(-0.151, -0.553, 1.1655);
  StaticBody floor(world, spoon_body, spoon_shapes, 0);
  floor.set_link_poses({floor_centre});
  Eigen::Isometry3d start = floor_centre;
  start.translation() += Eigen::Vector3d(-0.00495, 0.00002, 0.0055);
  RigidBodyInstance food(world, food_body.links[0], food_shapes.link(0), start,
                         Eigen::Vector3d(0, 0, -9.81), 1);
  for (int i = 0; i < 25; ++i) world.step();
  const Eigen::Vector3d rest = food.position() - floor_centre.translation();
  EXPECT_NEAR(rest.z(), 0.005, 1e-3);
  EXPECT_NEAR(rest.x(), -0.00495, 1e-4);
  EXPECT_NEAR(rest.y(), 0.00002, 1e-4);
}

}  // namespace
}  // namespace assistive_sim
