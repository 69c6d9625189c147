#include <gtest/gtest.h>

#include "arm_configurations.hpp"
#include "assistive_sim/collision_queries.hpp"
#include "assistive_sim/cup.hpp"
#include "assistive_sim/drinking_task.hpp"
#include "assistive_sim/env.hpp"
#include "assistive_sim/props.hpp"
#include "assistive_sim/task_registry.hpp"

namespace assistive_sim {
namespace {

class DrinkingTaskTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { assets_ = DrinkingAssets::load(); }
  static std::shared_ptr<const DrinkingAssets> assets_;
};
std::shared_ptr<const DrinkingAssets> DrinkingTaskTest::assets_;

int count_in_cup(const DrinkingTask& task) {
  int n = 0;
  for (const Eigen::Vector3d& p : task.water_positions()) n += task.in_cup(p) ? 1 : 0;
  return n;
}

TEST(CupTest, FrameAndCentresFollowDrinkingPy) {
  EXPECT_TRUE(cup::top_centre_in_tool().isApprox(Eigen::Vector3d(0, 0.115, 0), 1e-12));
  EXPECT_TRUE(cup::bottom_centre_in_tool().isApprox(Eigen::Vector3d(0, -0.01, 0), 1e-12));
  EXPECT_NEAR(cup::roll_of(Eigen::Matrix3d::Identity()), 0.0, 1e-12);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_NEAR(cup::roll_of(r), 1.1, 1e-12);
}

TEST(CupTest, MassPropertiesAreThoseOfPyBulletsCreateMultiBodyOfTheCupMesh) {
  // Centre of mass at the mesh origin (the tool frame) and the inertia of the bounding box of
  // plastic_coffee_cup_vhacd.obj at scale 0.045 (93.7 mm across, 125.1 mm along tool y), 1 kg.
  const LinkDescription cup = cup::link();
  EXPECT_DOUBLE_EQ(cup.mass, 1.0);
  EXPECT_TRUE(cup.com_frame.isApprox(Eigen::Isometry3d::Identity()));
  const double across2 = 0.0937 * 0.0937, along2 = 0.1251 * 0.1251;
  EXPECT_NEAR(cup.principal_inertia.x(), (across2 + along2) / 12.0, 1e-15);
  EXPECT_NEAR(cup.principal_inertia.y(), 2 * across2 / 12.0, 1e-15);
  EXPECT_NEAR(cup.principal_inertia.z(), (across2 + along2) / 12.0, 1e-15);
}

TEST(CupTest, ShapeIsThatOfTheCoffeeCupMeshsHulls) {
  // plastic_coffee_cup_vhacd.obj at scale 0.045: the floor's top 7 mm above the mesh's bottom (the
  // tool origin), inner radius 33 mm there, 42 mm from 98 mm up to the rim at 125.5 mm.
  EXPECT_TRUE(cup::rim_centre_in_tool().isApprox(Eigen::Vector3d(0, 0.1255, 0), 1e-12));
  EXPECT_NEAR((cup::rim_centre_in_tool() - cup::top_centre_in_tool()).norm(), 0.0105, 1e-12);
  EXPECT_NEAR(cup::lip_radius(), 0.047, 1e-12);
  FclBody cup_fcl(std::make_shared<const FclShapes>(props::single_link_body("cup", cup::link())));
  cup_fcl.set_link_poses({Eigen::Isometry3d::Identity()});
  // A 1 mm probe sphere at (radius, y, 0) of the tool frame: free where the hulls are hollow, in
  // collision in the wall or the floor.
  const auto hits = [&cup_fcl](double radius, double y) {
    LinkDescription probe;
    probe.name = "probe";
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Eigen::Vector3d(radius, y, 0);
    probe.collision.push_back(Shape::sphere(0.001, at));
    FclBody probe_fcl(std::make_shared<const FclShapes>(props::single_link_body("probe", probe)));
    probe_fcl.set_link_poses({Eigen::Isometry3d::Identity()});
    BodyCollisionRequest request;
    request.a = &probe_fcl;
    request.b = &cup_fcl;
    BodyCollisionResult result;
    return collide_bodies(request, result);
  };
  EXPECT_FALSE(hits(0.0, 0.009));    // just above the floor
  EXPECT_TRUE(hits(0.0, 0.004));     // in the floor
  EXPECT_FALSE(hits(0.030, 0.012));  // inside the taper near the floor ...
  EXPECT_TRUE(hits(0.037, 0.012));   // ... and in its wall
  EXPECT_FALSE(hits(0.039, 0.11));   // inside the band ...
  EXPECT_TRUE(hits(0.044, 0.11));    // ... and in its wall
  EXPECT_FALSE(hits(0.044, 0.128));  // above the rim
}

TEST(CupTest, InCylinderPredicateOnConstructedPoints) {
  const Eigen::Vector3d bottom(0, 0, 0), top(0, 0, 0.125);
  EXPECT_TRUE(cup::in_cylinder(bottom, top, 0.05, Eigen::Vector3d(0.01, 0.02, 0.05)));
  EXPECT_TRUE(cup::in_cylinder(bottom, top, 0.05, Eigen::Vector3d(0.0499, 0, 0.1)));
  EXPECT_FALSE(cup::in_cylinder(bottom, top, 0.05, Eigen::Vector3d(0.0501, 0, 0.1)));
  EXPECT_FALSE(cup::in_cylinder(bottom, top, 0.05, Eigen::Vector3d(0, 0, 0.126)));
  EXPECT_FALSE(cup::in_cylinder(bottom, top, 0.05, Eigen::Vector3d(0, 0, -0.001)));
  // Tilted axis: the same point relative to the axis.
  const Eigen::Vector3d tilted_top(0.125, 0, 0);
  EXPECT_TRUE(cup::in_cylinder(bottom, tilted_top, 0.05, Eigen::Vector3d(0.1, 0.04, 0)));
  EXPECT_FALSE(cup::in_cylinder(bottom, tilted_top, 0.05, Eigen::Vector3d(0.1, 0, 0.06)));
}

TEST_F(DrinkingTaskTest, ObservationFollowsTheReferenceLayoutInTheRobotFrame) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(1001, obs);
  ASSERT_EQ(obs.size(), 25);
  EXPECT_EQ(task.observation_size(), 25);
  EXPECT_EQ(task.action_size(), 7);
  EXPECT_TRUE(task.start_pose_collision_free());
  const Eigen::Isometry3d to_robot = assets_->robot.base.inverse();
  const Eigen::Isometry3d cup = to_robot * task.cup_pose();  // the cup base, not its top
  EXPECT_LT((obs.segment<3>(0) - cup.translation()).norm(), 1e-9);
  const Eigen::Quaterniond q(obs[6], obs[3], obs[4], obs[5]);
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  EXPECT_GE(obs[6], 0.0);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(cup.linear(), 1e-9));
  EXPECT_LT((obs.segment<3>(7) - (cup.translation() - to_robot * task.mouth_position())).norm(),
            1e-9);
  for (int a = 0; a < 7; ++a) {
    EXPECT_GE(obs[10 + a], -M_PI);
    EXPECT_LT(obs[10 + a], M_PI);
    const double measured = task.robot().joint_position(assets_->robot.arm_joints[a]);
    EXPECT_NEAR(std::remainder(obs[10 + a] - measured, 2 * M_PI), 0.0, 1e-9);
  }
  EXPECT_NEAR(Eigen::Vector4d(obs.segment<4>(20)).norm(), 1.0, 1e-9);
  EXPECT_GE(obs[24], 0.0);
  // The cup starts upright: its axis (top - bottom) is world up within the IK tolerance.
  const Eigen::Vector3d axis = (task.cup_top_centre() - task.cup_bottom_centre()).normalized();
  EXPECT_GT(axis.z(), 0.99);
}

TEST_F(DrinkingTaskTest, StartPosesHoldTheCupUprightWithArmConfigurationsThatVary) {
  std::vector<Eigen::VectorXd> arms;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    DrinkingTask task(assets_);
    Eigen::VectorXd obs;
    task.reset(seed, obs);
    EXPECT_TRUE(task.start_pose_collision_free()) << "seed " << seed;
    EXPECT_GT((task.cup_top_centre() - task.cup_bottom_centre()).normalized().z(), 0.99);
    arms.push_back(obs.segment<7>(10));
  }
  // ik_random_restarts' random rest poses: the redundant arm is not in one configuration.
  EXPECT_GE(test::distinct_configuration_pairs(arms), 20);  // of 28
}

TEST_F(DrinkingTaskTest, SixtyFourWaterSpheresSettleInTheCup) {
  EXPECT_EQ(assets_->config.water_count(), 64);
  EXPECT_EQ(assets_->config.success_count(), 48);
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(3, obs);
  ASSERT_EQ(task.water_positions().size(), 64u);
  // The floor's top is 17 mm above the predicate's bottom centre, as the mesh's is above
  // drinking.py's: every sphere is held, also those of the bottom layer that the stack presses a
  // few mm into the floor (10 solver iterations, contact ERP 0.08).
  EXPECT_EQ(count_in_cup(task), 64);
  const Eigen::Vector3d bottom = task.cup_bottom_centre();
  for (const Eigen::Vector3d& p : task.water_positions()) {
    // Settled: on the floor or on each other, below the spawn height (7.5 cm above the base).
    EXPECT_GT(p.z() - bottom.z(), 0.01);
    EXPECT_LT(p.z() - bottom.z(), 0.07);
  }
}

TEST_F(DrinkingTaskTest, RewardIsTheSumOfItsTermsAndMatchesHandComputedTerms) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(7, obs);
  StepInfo info;
  const Eigen::VectorXd action = Eigen::VectorXd::Constant(7, 2.0);  // clipped for control only
  const double reward = task.step(action, obs, info);
  double sum = 0;
  for (const RewardTerm& t : info.reward_terms) sum += t.value;
  EXPECT_DOUBLE_EQ(reward, sum);
  EXPECT_EQ(info.reward_terms.size(), 9u);
  EXPECT_NEAR(info.term("action"), -0.01 * action.norm(), 1e-12);
  EXPECT_NEAR(info.term("distance"), -(task.mouth_position() - task.cup_top_centre()).norm(),
              1e-12);
  EXPECT_NEAR(info.term("tilt"), -0.1 * std::abs(task.cup_roll() - M_PI / 2), 1e-12);
  EXPECT_NEAR(info.term("preference_force_nontarget"), -0.01 * info.force_on_human, 1e-12);
  EXPECT_LE(info.term("preference_velocity"), 0.0);
  EXPECT_EQ(info.term("water"), 0.0);
}

TEST_F(DrinkingTaskTest, WaterAtTheMouthIsDrunkAndSuccessNeedsExactlyFortyEight) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(3, obs);  // a seed whose held cup loses no sphere in these 48 steps
  // One sphere per step, dropped from 4.9 cm above the mouth: it falls onto the mouth point in
  // the 0.1 s of one control step and is drunk.
  const Eigen::Vector3d drop = task.mouth_position() + Eigen::Vector3d(0, 0, 0.049);
  StepInfo info;
  for (int i = 0; i < 47; ++i) {
    task.place_water(i, drop);
    task.step(Eigen::VectorXd::Zero(7), obs, info);
    ASSERT_EQ(info.counter("water_in_mouth"), i + 1);
    EXPECT_NEAR(info.term("water"), 10.0, 1e-9);
    EXPECT_LT(info.term("preference_food_velocity"), 0.0);  // it arrives moving
  }
  EXPECT_FALSE(info.success);
  task.place_water(47, drop);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.counter("water_in_mouth"), 48);
  EXPECT_TRUE(info.success);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.term("water"), 0.0);
  EXPECT_TRUE(info.success);  // monotone
}

TEST_F(DrinkingTaskTest, WaterFarFromTheCupIsSpilledOnceAndWaterInTheCupIsNot) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  // A seed whose water all stays at the cup through the reset's 50 settling steps (on seeds 2
  // and 9 of 1-12 one particle leaves it there and lies on the floor).
  task.reset(10, obs);
  // On the floor, far from cup and mouth.
  task.place_water(0, Eigen::Vector3d(0.5, -1.0, 0.006));
  task.place_water(1, Eigen::Vector3d(0.6, -1.0, 0.006));
  StepInfo info;
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.counter("water_spilled"), 2);
  EXPECT_NEAR(info.term("water"), -2.0, 1e-9);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.counter("water_spilled"), 2);  // counted once
  EXPECT_EQ(info.term("water"), 0.0);
  // The other 62 stay in the cup (none more spilled); the two are not in it.
  EXPECT_FALSE(task.in_cup(task.water_positions()[0]));
  EXPECT_FALSE(task.in_cup(task.water_positions()[1]));
}

TEST_F(DrinkingTaskTest, WaterTouchingThePersonCountsAsAHitOnce) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(11, obs);
  // Dropped 15 cm above the head link's origin: it lands on the top of the head within the step.
  const Eigen::Vector3d head = assets_->robot.base * Eigen::Vector3d(obs.segment<3>(17));
  task.place_water(0, head + Eigen::Vector3d(0, 0, 0.15));
  StepInfo info;
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.term("preference_food_hit"), -1.0);
  task.step(Eigen::VectorXd::Zero(7), obs, info);
  EXPECT_EQ(info.term("preference_food_hit"), 0.0);
}

TEST_F(DrinkingTaskTest, WaterStaysInAStillUprightCupForTwoHundredSteps) {
  Env env(std::make_unique<DrinkingTask>(assets_), EnvConfig{200, false});
  env.reset(1001);
  StepResult result;
  do {
    env.step(Eigen::VectorXd::Zero(7), result);
  } while (!result.truncated);
  EXPECT_EQ(result.info.counter("water_spilled"), 0);
  EXPECT_EQ(result.info.counter("water_in_mouth"), 0);
  EXPECT_EQ(result.info.counter("water_in_cup"), 64);
}

TEST_F(DrinkingTaskTest, TippingTheCupSpillsTheWater) {
  DrinkingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(14, obs);
  StepInfo info;
  Eigen::VectorXd tip = Eigen::VectorXd::Zero(7);
  tip[6] = 1.0;  // joint 7 turns the cup about the forearm axis
  task.step(tip, obs, info);
  for (int s = 1; s < 120 && info.counter("water_spilled") < 32; ++s) task.step(tip, obs, info);
  EXPECT_GE(info.counter("water_spilled"), 32);
  EXPECT_LT(count_in_cup(task), 32);
  EXPECT_EQ(info.counter("water_in_cup"), count_in_cup(task));  // nothing reached the mouth
}

TEST_F(DrinkingTaskTest, SameSeedAndActionsGiveBitwiseIdenticalEpisodes) {
  DrinkingTask a(assets_), b(assets_);
  Eigen::VectorXd obs_a, obs_b;
  StepInfo info_a, info_b;
  a.reset(21, obs_a);
  for (int s = 0; s < 5; ++s) a.step(Eigen::VectorXd::Constant(7, 0.7), obs_a, info_a);
  a.reset(17, obs_a);  // a second episode on a used task
  b.reset(17, obs_b);
  ASSERT_EQ(obs_a, obs_b);
  for (int s = 0; s < 15; ++s) {
    const Eigen::VectorXd action = Eigen::VectorXd::Constant(7, std::sin(0.3 * s));
    const double ra = a.step(action, obs_a, info_a);
    const double rb = b.step(action, obs_b, info_b);
    ASSERT_EQ(obs_a, obs_b) << "step " << s;
    ASSERT_EQ(ra, rb) << "step " << s;
  }
}

TEST(DrinkingRegistryTest, DrinkingIsRegistered) {
  EXPECT_EQ(task_factory("drinking")()->name(), "drinking");
}

TEST(DrinkingImpairmentTest, DefaultDrawsAssistiveGymsRandomImpairment) {
  EXPECT_EQ(DrinkingConfig().impairments, all_impairments());
}

TEST(DrinkingImpairmentTest, TremorShakesTheHeadAndTheMouthFollowsOtherKindsKeepItStill) {
  for (human_model::ImpairmentKind kind :
       {human_model::ImpairmentKind::kTremor, human_model::ImpairmentKind::kNone}) {
    DrinkingConfig config;
    config.impairments = {kind};
    const auto assets = DrinkingAssets::load(config);
    DrinkingTask task(assets), twin(assets);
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
