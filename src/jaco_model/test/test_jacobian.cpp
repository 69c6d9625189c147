#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "jaco_model/jacobian.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::Data;
using jaco_model::Model;
using jaco_model::test_support::jaco;

// Central differences of FK: linear velocity of the frame origin and the rotation vector of
// R(q + h) R(q - h)^T, per unit joint velocity.
jaco_model::Matrix6Xd finite_difference_jacobian(const Model& model, const Eigen::VectorXd& q,
                                                 int frame, double step) {
  Data data(model);
  jaco_model::Matrix6Xd jacobian(6, model.nq);
  for (int i = 0; i < model.nq; ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += step;
    minus[i] -= step;
    jaco_model::forward_kinematics(model, data, plus);
    const Eigen::Isometry3d pose_plus = jaco_model::frame_pose(model, data, frame);
    jaco_model::forward_kinematics(model, data, minus);
    const Eigen::Isometry3d pose_minus = jaco_model::frame_pose(model, data, frame);
    const Eigen::AngleAxisd rotation(pose_plus.linear() * pose_minus.linear().transpose());
    jacobian.col(i) << (pose_plus.translation() - pose_minus.translation()) / (2 * step),
        rotation.angle() * rotation.axis() / (2 * step);
  }
  return jacobian;
}

TEST(FrameJacobian, MatchesCentralDifferencesOfForwardKinematics) {
  const Model& model = jaco();
  Data data(model);
  std::mt19937_64 rng(7);
  for (const char* frame_name : {"j2s7s300_end_effector", "spoon_mount", "scooper_mount",
                                 "j2s7s300_link_finger_tip_2", "j2s7s300_link_4"}) {
    const int frame = model.frame_id(frame_name);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = jaco_model::random_configuration(model, rng);
      const jaco_model::Matrix6Xd expected = finite_difference_jacobian(model, q, frame, 1e-6);
      const jaco_model::Matrix6Xd& actual = jaco_model::frame_jacobian(model, data, q, frame);
      EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), 1e-7) << frame_name;
    }
  }
}

TEST(FrameJacobian, JointsThatDoNotMoveTheFrameHaveZeroColumns) {
  const Model& model = jaco();
  Data data(model);
  std::mt19937_64 rng(8);
  const Eigen::VectorXd q = jaco_model::random_configuration(model, rng);
  const jaco_model::Matrix6Xd& end_effector =
      jaco_model::frame_jacobian(model, data, q, model.frame_id("j2s7s300_end_effector"));
  EXPECT_TRUE(end_effector.rightCols(3).isZero());
  EXPECT_GT(end_effector.leftCols(7).colwise().norm().minCoeff(), 0.5);  // unit angular part
  const jaco_model::Matrix6Xd& finger =
      jaco_model::frame_jacobian(model, data, q, model.frame_id("j2s7s300_link_finger_tip_1"));
  EXPECT_FALSE(finger.col(7).isZero());
  EXPECT_TRUE(finger.col(8).isZero());
  EXPECT_TRUE(finger.col(9).isZero());
}

TEST(FrameJacobian, PlanarSampleMatchesClosedForm) {
  const Model model = jaco_model::sample::planar_3dof();
  Data data(model);
  const Eigen::Vector3d q(0.4, 0.9, -1.3);
  const jaco_model::Matrix6Xd& jacobian =
      jaco_model::frame_jacobian(model, data, q, model.frame_id("tip"));
  const double a = q[0], b = q[0] + q[1], c = q[0] + q[1] + q[2];
  Eigen::Matrix<double, 6, 3> expected = Eigen::Matrix<double, 6, 3>::Zero();
  expected.row(0) << -std::sin(a) - 0.5 * std::sin(b) - 0.25 * std::sin(c),
      -0.5 * std::sin(b) - 0.25 * std::sin(c), -0.25 * std::sin(c);
  expected.row(1) << std::cos(a) + 0.5 * std::cos(b) + 0.25 * std::cos(c),
      0.5 * std::cos(b) + 0.25 * std::cos(c), 0.25 * std::cos(c);
  expected.row(5) << 1, 1, 1;
  EXPECT_TRUE(jacobian.isApprox(expected, 1e-12));
}

TEST(FrameJacobian, BadFrameIdNamesTheRange) {
  const Model& model = jaco();
  Data data(model);
  EXPECT_THROW(jaco_model::frame_jacobian(model, data, Eigen::VectorXd::Zero(10), -1),
               std::invalid_argument);
}

}  // namespace
