#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arm_configurations.hpp"
#include "assistive_sim/env.hpp"
#include "assistive_sim/feeding_task.hpp"
#include "assistive_sim/props.hpp"
#include "assistive_sim/vector_env.hpp"

namespace assistive_sim {
namespace {

class FeedingTaskTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { assets_ = FeedingAssets::load(); }
  static std::shared_ptr<const FeedingAssets> assets_;
};
std::shared_ptr<const FeedingAssets> FeedingTaskTest::assets_;

TEST(SpoonTest, MassPropertiesAreThoseOfPyBulletsCreateMultiBodyOfTheSpoonMesh) {
  // Centre of mass at the mesh origin (the spoon frame) and the inertia of the bounding box of
  // spoon_vhacd.obj at scale 0.08 (35.9 x 16.7 x 169.2 mm), 1 kg.
  const LinkDescription spoon = props::spoon();
  EXPECT_DOUBLE_EQ(spoon.mass, 1.0);
  EXPECT_TRUE(spoon.com_frame.isApprox(Eigen::Isometry3d::Identity()));
  const double x2 = 0.0359 * 0.0359, y2 = 0.0167 * 0.0167, z2 = 0.1692 * 0.1692;
  EXPECT_NEAR(spoon.principal_inertia.x(), (y2 + z2) / 12.0, 1e-15);
  EXPECT_NEAR(spoon.principal_inertia.y(), (x2 + z2) / 12.0, 1e-15);
  EXPECT_NEAR(spoon.principal_inertia.z(), (x2 + y2) / 12.0, 1e-15);
}

TEST_F(FeedingTaskTest, ObservationFollowsTheReferenceLayoutInTheRobotFrame) {
  FeedingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(1001, obs);
  ASSERT_EQ(obs.size(), 25);
  EXPECT_TRUE(task.start_pose_collision_free());
  const Eigen::Isometry3d to_robot = assets_->robot.base.inverse();
  const Eigen::Isometry3d spoon = to_robot * task.spoon_pose();
  EXPECT_LT((obs.segment<3>(0) - spoon.translation()).norm(), 1e-9);
  const Eigen::Quaterniond q(obs[6], obs[3], obs[4], obs[5]);  // stored x, y, z, w
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  EXPECT_GE(obs[6], 0.0);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(spoon.linear(), 1e-9));
  EXPECT_LT((obs.segment<3>(7) - (spoon.translation() - to_robot * task.mouth_position())).norm(),
            1e-9);
  for (int a = 0; a < 7; ++a) {
    EXPECT_GE(obs[10 + a], -M_PI);
    EXPECT_LT(obs[10 + a], M_PI);
    const double measured = task.robot().joint_position(assets_->robot.arm_joints[a]);
    EXPECT_NEAR(std::remainder(obs[10 + a] - measured, 2 * M_PI), 0.0, 1e-9);
  }
  EXPECT_NEAR(Eigen::Vector4d(obs.segment<4>(20)).norm(), 1.0, 1e-9);
  // The spoon starts about 0.55 m from the mouth, below and in front of the face.
  EXPECT_GT(obs.segment<3>(7).norm(), 0.3);
  EXPECT_LT(obs.segment<3>(7).norm(), 0.8);
}

TEST_F(FeedingTaskTest, StartPosesHoldTheSpoonAtTheTargetWithArmConfigurationsThatVary) {
  std::vector<Eigen::VectorXd> arms;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    FeedingTask task(assets_);
    Eigen::VectorXd obs;
    task.reset(seed, obs);
    EXPECT_TRUE(task.start_pose_collision_free()) << "seed " << seed;
    arms.push_back(obs.segment<7>(10));
  }
  // ik_random_restarts' random rest poses: the redundant arm is not in one configuration.
  EXPECT_GE(test::distinct_configuration_pairs(arms), 20);  // of 28
}

TEST_F(FeedingTaskTest, RewardIsTheSumOfItsTermsAndMatchesHandComputedTerms) {
  FeedingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(7, obs);
  StepInfo info;
  const Eigen::VectorXd action = Eigen::VectorXd::Constant(7, 2.0);  // clipped for control only
  const double reward = task.step(action, obs, info);
  double sum = 0;
  for (const RewardTerm& t : info.reward_terms) sum += t.value;
  EXPECT_DOUBLE_EQ(reward, sum);
  EXPECT_EQ(info.reward_terms.size(), 8u);
  EXPECT_NEAR(info.term("action"), -0.01 * action.norm(), 1e-12);
  EXPECT_NEAR(info.term("distance"),
              -(task.mouth_position() - task.spoon_pose().translation()).norm(), 1e-12);
  EXPECT_NEAR(info.term("preference_force_nontarget"), -0.01 * info.force_on_human, 1e-12);
  EXPECT_LE(info.term("preference_velocity"), 0.0);
  EXPECT_THROW(info.term("nope"), std::invalid_argument);
}

TEST_F(FeedingTaskTest, SuccessNeedsSixOfEightFood) {
  EXPECT_EQ(assets_->config.food_count(), 8);
  EXPECT_EQ(assets_->config.success_count(), 6);
}

TEST_F(FeedingTaskTest, FoodDroppedIntoTheMouthIsEatenAndRewarded) {
  FeedingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(4, obs);
  // A sphere falls 5.9 cm in one 0.1 s control step: two rows of three (the head nearly upright
  // on this seed), released 5.9 and 7 cm above points 2.2 cm in front of the mouth (clear of the
  // nose, 1.2-1.6 cm out), end within 2.8 cm of it.
  Eigen::Vector3d front = task.head_pose().linear() * Eigen::Vector3d(0, -1, 0);
  front.z() = 0.0;
  front.normalize();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(front);
  for (int i = 0; i < 6; ++i) {
    task.place_food(i, task.mouth_position() + 0.022 * front + 0.012 * (i % 3 - 1) * across +
                           Eigen::Vector3d(0, 0, 0.059 + 0.011 * (i / 3)));
  }
  StepInfo info;
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.counter("food_in_mouth"), 6);
  EXPECT_TRUE(info.success);
  EXPECT_GE(info.term("food"), 6 * 20.0 - 2 * 5.0);
  EXPECT_LT(info.term("preference_food_velocity"), 0.0);  // they arrive moving
}

TEST_F(FeedingTaskTest, TiltingTheSpoonOverSpillsTheFood) {
  FeedingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(11, obs);
  StepInfo info;
  Eigen::VectorXd roll = Eigen::VectorXd::Zero(7);
  roll[6] = 1.0;  // joint 7 turns the spoon about the forearm axis
  task.step(roll, obs, info);
  for (int s = 1; s < 100 && info.counter("food_spilled") < 8; ++s) task.step(roll, obs, info);
  EXPECT_EQ(info.counter("food_spilled"), 8);
  EXPECT_EQ(info.counter("food_in_mouth"), 0);
}

TEST_F(FeedingTaskTest, WithZeroActionsNoFoodSpillsInTwoHundredStepsOnTenSeeds) {
  EnvConfig config;
  config.terminate_on_success = false;
  Env env(std::make_unique<FeedingTask>(assets_), config);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.action_size());
  // Seeds 1001 and 1010 spilled while sphere-box contacts went through GJK.
  for (std::uint64_t seed = 1001; seed < 1011; ++seed) {
    env.reset(seed);
    StepResult result;
    do {
      env.step(zero, result);
    } while (!result.truncated);
    EXPECT_EQ(result.info.counter("food_spilled"), 0) << "seed " << seed;
    EXPECT_EQ(result.info.counter("food_in_mouth"), 0) << "seed " << seed;
  }
}

TEST_F(FeedingTaskTest, SameSeedAndActionsGiveBitwiseIdenticalEpisodes) {
  const TaskFactory factory = [] { return std::make_unique<FeedingTask>(assets_); };
  VectorEnv envs(factory, 3, 1);
  std::vector<Eigen::VectorXd> obs;
  envs.reset({5, 6, 5}, obs);
  EXPECT_EQ(obs[0], obs[2]);
  std::vector<StepResult> results;
  for (int s = 0; s < 15; ++s) {
    std::vector<Eigen::VectorXd> actions(3, Eigen::VectorXd::Constant(7, std::sin(0.3 * s)));
    envs.step(actions, results);
    // Envs 0 and 2 share seed and actions; env 1 runs between them on the same thread.
    ASSERT_EQ(results[0].observation, results[2].observation) << "step " << s;
    ASSERT_EQ(results[0].reward, results[2].reward) << "step " << s;
  }
}

TEST_F(FeedingTaskTest, ResetForgetsThePreviousEpisode) {
  FeedingTask a(assets_), b(assets_);
  Eigen::VectorXd obs_a, obs_b;
  StepInfo info;
  a.reset(99, obs_a);
  for (int s = 0; s < 10; ++s) a.step(Eigen::VectorXd::Constant(7, 0.5), obs_a, info);
  a.reset(42, obs_a);
  b.reset(42, obs_b);
  EXPECT_EQ(obs_a, obs_b);
  a.step(Eigen::VectorXd::Constant(7, -0.3), obs_a, info);
  b.step(Eigen::VectorXd::Constant(7, -0.3), obs_b, info);
  EXPECT_EQ(obs_a, obs_b);
}

TEST_F(FeedingTaskTest, VectorEnvReportsABadActionWithoutStoppingTheOthers) {
  const TaskFactory factory = [] { return std::make_unique<FeedingTask>(assets_); };
  VectorEnv envs(factory, 2, 2);
  std::vector<Eigen::VectorXd> obs;
  envs.reset({1, 2}, obs);
  std::vector<Eigen::VectorXd> actions = {Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(6)};
  std::vector<StepResult> results;
  EXPECT_THROW(envs.step(actions, results), std::invalid_argument);
  EXPECT_EQ(envs.env(0).elapsed_steps(), 1);
  EXPECT_EQ(envs.env(1).elapsed_steps(), 0);
}

TEST(FeedingImpairmentTest, DefaultDrawsAssistiveGymsRandomImpairment) {
  EXPECT_EQ(FeedingConfig().impairments, all_impairments());
}

TEST(FeedingImpairmentTest, TremorShakesTheHeadAndTheMouthFollowsOtherKindsKeepItStill) {
  for (human_model::ImpairmentKind kind :
       {human_model::ImpairmentKind::kTremor, human_model::ImpairmentKind::kNone}) {
    FeedingConfig config;
    config.impairments = {kind};
    const auto assets = FeedingAssets::load(config);
    FeedingTask task(assets), twin(assets);
    Eigen::VectorXd obs, twin_obs;
    task.reset(1002, obs);
    twin.reset(1002, twin_obs);
    ASSERT_EQ(task.impairment().kind, kind);
    const Eigen::VectorXd head_at_reset = obs.segment<7>(17);
    StepInfo info;
    std::vector<double> head_moves;
    for (int s = 0; s < 4; ++s) {
      const Eigen::VectorXd previous = obs.segment<7>(17);
      task.step(Eigen::VectorXd::Zero(7), obs, info);
      twin.step(Eigen::VectorXd::Zero(7), twin_obs, info);
      ASSERT_EQ(obs, twin_obs) << "bitwise deterministic, step " << s;
      head_moves.push_back((obs.segment<7>(17) - previous).norm());
      // The observed mouth offset is from the current mouth.
      const Eigen::Isometry3d to_robot = assets->robot.base.inverse();
      EXPECT_LT((obs.segment<3>(7) - (obs.segment<3>(0) - to_robot * task.mouth_position())).norm(),
                1e-9);
    }
    if (kind == human_model::ImpairmentKind::kTremor) {
      for (double move : head_moves) EXPECT_GT(move, 1e-4);  // it swings back and forth
    } else {
      EXPECT_EQ(obs.segment<7>(17), head_at_reset);
    }
  }
}

}  // namespace
}  // namespace assistive_sim
