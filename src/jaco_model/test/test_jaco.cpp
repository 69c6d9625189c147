#include <gtest/gtest.h>

#include <cmath>

#include "jaco_model/forward_kinematics.hpp"
#include "jaco_model/inverse_kinematics.hpp"
#include "jaco_model/jaco.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::Model;
using jaco_model::test_support::jaco;
namespace jaco_ns = jaco_model::jaco;

TEST(Jaco, RpyMatrixFollowsPybulletsEulerConvention) {
  // PyBullet: getQuaternionFromEuler([pi/2, 0, pi/2]) == (0.5, 0.5, 0.5, 0.5).
  const Eigen::Quaterniond q(jaco_ns::rpy_matrix({M_PI / 2, 0.0, M_PI / 2}));
  EXPECT_NEAR(std::abs(q.x()), 0.5, 1e-12);
  EXPECT_NEAR(q.x() * q.w(), 0.25, 1e-12);
  EXPECT_NEAR(q.y() * q.w(), 0.25, 1e-12);
  EXPECT_NEAR(q.z() * q.w(), 0.25, 1e-12);
  EXPECT_TRUE((jaco_ns::rpy_matrix({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY()));
}

TEST(Jaco, ToolMountFramesSitOnTheEndEffectorAtTheReferenceOffsets) {
  const Model& model = jaco();
  const int end_effector = model.link_id(jaco_ns::kEndEffectorLink);
  const double openings[] = {1.33, 0.63, 1.10, 1.05};
  int i = 0;
  for (jaco_ns::Tool tool : jaco_ns::kTools) {
    const jaco_ns::ToolMount& mount = jaco_ns::tool_mount(tool);
    const jaco_model::Frame& frame = model.frames[model.frame_id(mount.frame_name)];
    EXPECT_EQ(frame.link, end_effector);
    EXPECT_TRUE(frame.placement.isApprox(mount.placement()));
    EXPECT_DOUBLE_EQ(mount.gripper_opening, openings[i++]);
  }
  const jaco_ns::ToolMount& spoon = jaco_ns::tool_mount(jaco_ns::Tool::kSpoon);
  EXPECT_TRUE(spoon.position.isApprox(Eigen::Vector3d(0.10, -0.0225, 0.03)));
  EXPECT_EQ(jaco_ns::tool_mount(jaco_ns::Tool::kCup).frame_name, "cup_mount");
}

TEST(Jaco, FeedingMountsTheBaseBesideTheWheelchairFacingMinusY) {
  const jaco_ns::TaskPlacement& feeding = jaco_ns::task_placement(jaco_ns::Task::kFeeding);
  const Eigen::Isometry3d base = feeding.base_pose();
  EXPECT_TRUE(base.translation().isApprox(Eigen::Vector3d(-0.35, -0.3, 0.36)));
  EXPECT_TRUE((base.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_EQ(feeding.tool, jaco_ns::Tool::kSpoon);
  EXPECT_TRUE(jaco_ns::task_placement(jaco_ns::Task::kBedBathing)
                  .base_pose()
                  .translation()
                  .isApprox(Eigen::Vector3d(-0.9, 0.65, 0.6)));
}

TEST(Jaco, EveryTaskResetPoseIsReachableFromItsNominalBase) {
  const Model& model = jaco();
  jaco_model::Data data(model);
  for (jaco_ns::Task task : {jaco_ns::Task::kFeeding, jaco_ns::Task::kDrinking,
                             jaco_ns::Task::kBedBathing, jaco_ns::Task::kArmManipulation}) {
    const jaco_ns::TaskPlacement& placement = jaco_ns::task_placement(task);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = jaco_ns::rpy_matrix(placement.ee_rpy);
    target.translation() = placement.ee_target;
    jaco_model::IkRequest request;
    request.frame = model.frame_id(jaco_ns::kEndEffectorLink);
    request.target = placement.base_pose().inverse() * target;
    request.q_seed = Eigen::VectorXd::Zero(model.nq);
    jaco_model::IkResult result;
    EXPECT_TRUE(jaco_model::solve_ik(model, data, request, result))
        << "task " << static_cast<int>(task) << " error " << result.position_error;
  }
}

}  // namespace
