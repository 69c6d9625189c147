#include <gtest/gtest.h>

#include <cmath>
#include <jaco_model/jacobian.hpp>
#include <random>

#include "assistive_sim/arm_manipulation_task.hpp"
#include "assistive_sim/env.hpp"
#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {
namespace {

using human_model::Landmark;
using O = ArmManipulationObservation;

class ArmManipulationTaskTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { assets_ = ArmManipulationAssets::load(); }
  static std::shared_ptr<const ArmManipulationAssets> assets_;
};
std::shared_ptr<const ArmManipulationAssets> ArmManipulationTaskTest::assets_;

TEST_F(ArmManipulationTaskTest, ObservationFollowsTheCleanThirtyOneEntryLayout) {
  ArmManipulationTask task(assets_);
  EXPECT_EQ(task.observation_size(), 31);
  EXPECT_EQ(task.action_size(), 7);
  Eigen::VectorXd obs;
  task.reset(1001, obs);
  ASSERT_EQ(obs.size(), 31);
  ASSERT_TRUE(task.base_placement().found);
  const Eigen::Isometry3d to_robot = task.robot_base().inverse();
  const Eigen::Isometry3d tool = to_robot * task.tool_pose();
  EXPECT_LT((obs.segment<3>(O::kToolPose) - tool.translation()).norm(), 1e-9);
  const Eigen::Quaterniond q(obs[6], obs[3], obs[4], obs[5]);  // stored x, y, z, w
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  EXPECT_GE(obs[6], 0.0);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(tool.linear(), 1e-9));
  for (int a = 0; a < 7; ++a) {
    EXPECT_GE(obs[O::kJoints + a], -M_PI);
    EXPECT_LT(obs[O::kJoints + a], M_PI);
    const double measured = task.robot().joint_position(assets_->robot.arm_joints[a]);
    EXPECT_NEAR(std::remainder(obs[O::kJoints + a] - measured, 2 * M_PI), 0.0, 1e-9);
  }
  int at = O::kLandmarks;
  for (Landmark l : {Landmark::kRightShoulder, Landmark::kRightElbow, Landmark::kRightWrist,
                     Landmark::kStomach, Landmark::kWaist}) {
    EXPECT_LT((obs.segment<3>(at) - to_robot * task.landmark(l)).norm(), 1e-9) << at;
    at += 3;
  }
  EXPECT_EQ(obs[O::kToolForce], 0.0);
  EXPECT_EQ(obs[O::kForceOnHuman], 0.0);
  // The tool starts at the start pose (about 0.9 m from the base's end-effector target region).
  EXPECT_LT((task.robot().link_pose(assets_->robot.end_effector_link).translation() -
             assets_->config.start_position)
                .norm(),
            assets_->config.start_jitter * std::sqrt(3.0) + 0.03);
}

TEST_F(ArmManipulationTaskTest, ArmScoreIsTheNegatedSumOfTheTwoDistances) {
  EXPECT_DOUBLE_EQ(ArmManipulationTask::arm_score({0, 0, 0}, {0.3, 0.4, 0}, {1, 0, 0}, {1, 0, 2}),
                   -2.5);
  EXPECT_DOUBLE_EQ(ArmManipulationTask::arm_score({1, 2, 3}, {1, 2, 3}, {0, 0, 0}, {0, 0, 0}), 0.0);
}

TEST_F(ArmManipulationTaskTest, RewardIsTheSumOfItsTermsAndMatchesHandComputedTerms) {
  ArmManipulationTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(7, obs);
  StepInfo info;
  const Eigen::VectorXd action = Eigen::VectorXd::Constant(7, 2.0);  // clipped for control only
  const double reward = task.step(action, obs, info);
  double sum = 0.0;
  for (const RewardTerm& t : info.reward_terms) sum += t.value;
  EXPECT_DOUBLE_EQ(reward, sum);
  ASSERT_EQ(info.reward_terms.size(), 9u);
  const Eigen::Vector3d elbow = task.landmark(Landmark::kRightElbow);
  const double score = ArmManipulationTask::arm_score(elbow, task.landmark(Landmark::kStomach),
                                                      task.landmark(Landmark::kRightWrist),
                                                      task.landmark(Landmark::kWaist));
  EXPECT_NEAR(info.term("distance_human"), 0.5 * score, 1e-12);
  EXPECT_NEAR(info.term("distance_end_effector"),
              -0.5 * (task.tool_pose().translation() - elbow).norm(), 1e-12);
  EXPECT_NEAR(info.term("action"), -0.01 * action.norm(), 1e-12);
  EXPECT_NEAR(info.term("preference_high_target_force"), 0.0, 1e-12);  // no tool force >= 10 N
  EXPECT_LE(info.term("preference_velocity"), 0.0);
  EXPECT_LE(info.term("preference_force_nontarget"), 0.0);
  EXPECT_LE(info.term("preference_high_pressure"), 0.0);
  EXPECT_EQ(info.term("preference_food_hit"), 0.0);
  EXPECT_EQ(info.term("preference_food_velocity"), 0.0);
  EXPECT_EQ(info.force_on_human, obs[O::kForceOnHuman]);
  EXPECT_GE(task.best_score(), score);
  ASSERT_EQ(info.counters.size(), 1u);
  EXPECT_EQ(info.counter("best_score"), task.best_score());  // what the reports count
  EXPECT_THROW(info.counter("food_spilled"), std::invalid_argument);
}

TEST_F(ArmManipulationTaskTest, SuccessFiresExactlyAtTheThreshold) {
  // The same seed and actions give the same best score b; success needs best >= threshold.
  ArmManipulationConfig config;
  auto run = [](const std::shared_ptr<const ArmManipulationAssets>& assets, StepInfo& info) {
    ArmManipulationTask task(assets);
    Eigen::VectorXd obs;
    task.reset(3, obs);
    task.step(Eigen::VectorXd::Zero(7), obs, info);
    return task.best_score();
  };
  StepInfo info;
  const double best = run(assets_, info);
  EXPECT_EQ(info.success, best >= -0.7);
  auto custom = std::make_shared<ArmManipulationAssets>(*assets_);
  custom->config.task_success_threshold = best;
  EXPECT_EQ(run(custom, info), best);
  EXPECT_TRUE(info.success);
  custom->config.task_success_threshold = std::nextafter(best, 1.0);
  run(custom, info);
  EXPECT_FALSE(info.success);
}

TEST_F(ArmManipulationTaskTest, TheRaisedArmFallsOntoTheBedEdgeAndStaysDynamic) {
  ArmManipulationTask task(assets_);
  Eigen::VectorXd obs;
  StepInfo info;
  // props::bed at x = -0.1: the flat top (z 0.76) ends at x = -0.467, the rounded edge falls to
  // z 0.59 at its side, x = -0.613.
  const double mattress_top = 0.76, edge_bottom = 0.594, flat_end = -0.467;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    task.reset(seed, obs);
    const Eigen::Vector3d shoulder = task.landmark(Landmark::kRightShoulder);
    const Eigen::Vector3d elbow = task.landmark(Landmark::kRightElbow);
    const Eigen::Vector3d wrist = task.landmark(Landmark::kRightWrist);
    // Raised 60 deg out and 60 deg forward, the arm fell outward: the upper arm lies across the
    // rounded mattress edge and the forearm hangs over the side, above the floor.
    EXPECT_LT(elbow.z(), mattress_top + 0.03) << seed;
    EXPECT_GT(elbow.z(), edge_bottom) << seed;
    EXPECT_LT(elbow.x(), flat_end - 0.1) << seed;
    EXPECT_LT(elbow.x(), shoulder.x()) << seed;
    EXPECT_LT(wrist.z(), elbow.z()) << seed;
    EXPECT_GT(wrist.z(), 0.3) << seed;
    // Joint limits hold on the collider-less joint links too (pecs, shoulder): Bullet's soft
    // limit rows give way by a few centiradians under the arm's weight, not by radians.
    MultiBodyInstance& arm = task.human_arm();
    const BodyDescription& body = arm.description();
    for (int j = 0; j < static_cast<int>(body.joints.size()); ++j) {
      EXPECT_GE(arm.joint_position(j), body.joints[j].lower - 0.1) << seed << " joint " << j;
      EXPECT_LE(arm.joint_position(j), body.joints[j].upper + 0.1) << seed << " joint " << j;
    }
  }
  // Raise it again: under gravity -9.81 and the weak motors it falls back within a second.
  MultiBodyInstance& arm = task.human_arm();
  const std::vector<int> raise = {human_model::joint::kRightShoulderX,
                                  human_model::joint::kRightShoulderY};
  arm.reset_joints(raise, Eigen::Vector2d(60.0, -60.0) * M_PI / 180.0);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  const double raised = task.landmark(Landmark::kRightWrist).z();
  EXPECT_GT(raised, mattress_top + 0.2);
  for (int s = 0; s < 10; ++s) task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_LT(task.landmark(Landmark::kRightWrist).z(), raised - 0.2);
}

TEST_F(ArmManipulationTaskTest, ContactForcesFeedTheObservationAndThePreferenceTerms) {
  ArmManipulationTask task(assets_);
  Eigen::VectorXd obs;
  StepInfo info;
  // Seed 1002 (a base near the arm): steer the scoop's tip onto the elbow until it presses harder
  // than the 10 N above which the other tasks penalise the tool's force.
  task.reset(1002, obs);
  const RobotRig& rig = assets_->robot;
  jaco_model::Data data(rig.kinematics);
  Eigen::VectorXd q = rig.nominal_kinematics_q();
  for (int s = 0; s < 80 && info.force_on_human <= 10.0; ++s) {
    for (int a = 0; a < 7; ++a) q[rig.arm_kinematics_index[a]] = obs[O::kJoints + a];
    const jaco_model::Matrix6Xd& jacobian =
        jaco_model::frame_jacobian(rig.kinematics, data, q, rig.tool_frame);
    const Eigen::Isometry3d& tool = data.frame_poses[rig.tool_frame];
    ToolIkStep step;
    step.point_offset = tool.linear() * Eigen::Vector3d(0.05, 0.0, 0.0);  // the scoop's tip
    step.position_error = obs.segment<3>(O::kElbow) - (tool.translation() + step.point_offset);
    if (step.position_error.norm() > 0.03) step.position_error *= 0.03 / step.position_error.norm();
    step.free_axis = Eigen::Vector3d::Zero();
    step.rotation_error = Eigen::Vector3d::Zero();
    task.step(tool_ik_action(rig, jacobian, step, assets_->config.gains), obs, info);
  }
  EXPECT_GT(info.force_on_human, 10.0);
  EXPECT_EQ(obs[O::kForceOnHuman], info.force_on_human);
  EXPECT_GT(obs[O::kToolForce], 0.0);
  EXPECT_LT(info.term("preference_high_pressure"), 0.0);  // tool force / its contact points
  EXPECT_LE(info.term("preference_force_nontarget"), 0.0);
  // arm_manipulation.py passes no tool force at target: lifting the arm is not penalised as a
  // high force, only through the pressure.
  EXPECT_EQ(info.term("preference_high_target_force"), 0.0);
  task.reset(1001, obs);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.force_on_human, 0.0);
  EXPECT_EQ(obs[O::kToolForce], 0.0);
  EXPECT_EQ(info.term("preference_high_pressure"), 0.0);
  EXPECT_EQ(info.term("preference_force_nontarget"), 0.0);
  EXPECT_EQ(info.term("preference_high_target_force"), 0.0);
}

TEST_F(ArmManipulationTaskTest, SameSeedAndActionsGiveBitwiseIdenticalObservations) {
  auto rollout = [](const std::shared_ptr<const ArmManipulationAssets>& assets) {
    ArmManipulationTask task(assets);
    std::vector<Eigen::VectorXd> out(1);
    task.reset(42, out[0]);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    StepInfo info;
    for (int s = 0; s < 20; ++s) {
      Eigen::VectorXd a(7);
      for (int i = 0; i < 7; ++i) a[i] = u(rng);
      out.emplace_back();
      task.step(a, out.back(), info);
    }
    return out;
  };
  const auto a = rollout(assets_);
  const auto b = rollout(assets_);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "step " << i;
}

TEST_F(ArmManipulationTaskTest, TheRegistryMakesItByName) {
  Env env = Env::make("arm_manipulation");
  EXPECT_EQ(env.observation_size(), 31);
  EXPECT_EQ(env.action_size(), 7);
}

}  // namespace
}  // namespace assistive_sim
