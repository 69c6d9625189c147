#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "assistive_sim/bed_bathing_task.hpp"
#include "assistive_sim/env.hpp"
#include "assistive_sim/props.hpp"
#include "assistive_sim/task_registry.hpp"

namespace assistive_sim {
namespace {

using human_model::Landmark;
using O = BedBathingObservation;

class BedBathingTaskTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { assets_ = BedBathingAssets::load(); }
  static std::shared_ptr<const BedBathingAssets> assets_;
};
std::shared_ptr<const BedBathingAssets> BedBathingTaskTest::assets_;

double distance_to_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d d = p - a;
  return (d - d.dot(axis) * axis).norm();
}

TEST(WiperTest, InertiaIsTheThreeLinksBoxesAboutTheirCommonCentreOfMass) {
  // PyBullet's loadURDF (no URDF_USE_INERTIA_FROM_FILE) gives each link its collision box's
  // inertia: handle 0.04 x 0.04 x 0.06, plate 0.10 x 0.05 x 0.01, cloth 0.09 x 0.04 x 0.005 m,
  // 0.1 kg each, centres at z -0.01, -0.035, -0.039 (mean -0.028).
  const LinkDescription wiper = props::wiper();
  EXPECT_DOUBLE_EQ(wiper.mass, 0.3);
  EXPECT_NEAR(wiper.com_frame.translation().z(), -0.028, 1e-12);
  const double offsets = 0.1 * (0.018 * 0.018 + 0.007 * 0.007 + 0.011 * 0.011);
  const double box = 0.1 / 12.0;
  const double ixx = box * ((0.04 * 0.04 + 0.06 * 0.06) + (0.05 * 0.05 + 0.01 * 0.01) +
                            (0.04 * 0.04 + 0.005 * 0.005));
  const double iyy = box * ((0.04 * 0.04 + 0.06 * 0.06) + (0.10 * 0.10 + 0.01 * 0.01) +
                            (0.09 * 0.09 + 0.005 * 0.005));
  const double izz = box * ((0.04 * 0.04 + 0.04 * 0.04) + (0.10 * 0.10 + 0.05 * 0.05) +
                            (0.09 * 0.09 + 0.04 * 0.04));
  EXPECT_NEAR(wiper.principal_inertia.x(), ixx + offsets, 1e-12);
  EXPECT_NEAR(wiper.principal_inertia.y(), iyy + offsets, 1e-12);
  EXPECT_NEAR(wiper.principal_inertia.z(), izz, 1e-12);
  EXPECT_FALSE(BedBathingConfig().wiper_urdf_link_inertia.has_value());
}

TEST(WiperTest, UrdfLinkInertiaReplacesEachLinksOwn) {
  const LinkDescription wiper = props::wiper(1.0);  // wiper.urdf, URDF_USE_INERTIA_FROM_FILE
  const double offsets = 0.1 * (0.018 * 0.018 + 0.007 * 0.007 + 0.011 * 0.011);
  EXPECT_NEAR(wiper.principal_inertia.x(), 3.0 + offsets, 1e-12);
  EXPECT_NEAR(wiper.principal_inertia.y(), 3.0 + offsets, 1e-12);
  EXPECT_NEAR(wiper.principal_inertia.z(), 3.0, 1e-12);
  EXPECT_THROW(props::wiper(0.0), std::invalid_argument);
}

TEST(WiperTest, TheClothIsTheShapeNamedByKWiperClothShape) {
  const LinkDescription wiper = props::wiper();
  ASSERT_GT(static_cast<int>(wiper.collision.size()), props::kWiperClothShape);
  const Shape& cloth = wiper.collision[static_cast<std::size_t>(props::kWiperClothShape)];
  EXPECT_TRUE(cloth.origin.isApprox(props::wiper_cloth_frame()));
  EXPECT_EQ(cloth.box_size, props::wiper_cloth().collision.front().box_size);
}

TEST_F(BedBathingTaskTest, ObservationFollowsTheReferenceTwentyFourEntryLayout) {
  BedBathingTask task(assets_);
  EXPECT_EQ(task.observation_size(), 24);
  EXPECT_EQ(task.action_size(), 7);
  Eigen::VectorXd obs;
  task.reset(1001, obs);
  ASSERT_EQ(obs.size(), 24);
  ASSERT_TRUE(task.base_placement().found);
  const Eigen::Isometry3d to_robot = task.base_placement().base.inverse();
  const Eigen::Isometry3d cloth = to_robot * task.cloth_pose();
  EXPECT_LT((obs.segment<3>(O::kClothPose) - cloth.translation()).norm(), 1e-9);
  EXPECT_LT(((task.tool_pose() * props::wiper_cloth_frame()).translation() -
             task.cloth_pose().translation())
                .norm(),
            1e-12);
  const Eigen::Quaterniond q(obs[6], obs[3], obs[4], obs[5]);  // stored x, y, z, w
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  EXPECT_GE(obs[6], 0.0);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(cloth.linear(), 1e-9));
  for (int a = 0; a < 7; ++a) {
    EXPECT_GE(obs[O::kJoints + a], -M_PI);
    EXPECT_LT(obs[O::kJoints + a], M_PI);
    const double measured = task.robot().joint_position(assets_->robot.arm_joints[a]);
    EXPECT_NEAR(std::remainder(obs[O::kJoints + a] - measured, 2 * M_PI), 0.0, 1e-9);
  }
  EXPECT_LT(
      (obs.segment<3>(O::kShoulder) - to_robot * task.landmark(Landmark::kRightShoulder)).norm(),
      1e-9);
  EXPECT_LT((obs.segment<3>(O::kElbow) - to_robot * task.landmark(Landmark::kRightElbow)).norm(),
            1e-9);
  EXPECT_LT((obs.segment<3>(O::kWrist) - to_robot * task.landmark(Landmark::kRightWrist)).norm(),
            1e-9);
  EXPECT_EQ(obs[O::kToolForce], 0.0);
  // The end effector starts at the jittered start pose, the wiper's cloth facing down.
  EXPECT_LT((task.robot().link_pose(assets_->robot.end_effector_link).translation() -
             assets_->config.start_position)
                .norm(),
            assets_->config.start_jitter * std::sqrt(3.0) + 0.03);
  EXPECT_GT(task.cloth_pose().linear().col(2).z(), 0.9);
}

TEST_F(BedBathingTaskTest, TargetsLieOnTheSettledArmCapsulesOfEitherPerson) {
  BedBathingTask task(assets_);
  Eigen::VectorXd obs;
  bool seen[2] = {false, false};
  for (std::uint64_t seed = 1; seed < 40 && !(seen[0] && seen[1]); ++seed) {
    task.reset(seed, obs);
    const int sex = task.sex();
    if (seen[sex]) continue;
    seen[sex] = true;
    // Reference §2.3: 81 + 48 = 129 (male), 56 + 35 = 91 (female).
    const std::size_t upper = sex == 0 ? 81 : 56, total = sex == 0 ? 129 : 91;
    const double upper_radius = sex == 0 ? 0.043 : 0.0355, fore_radius = sex == 0 ? 0.033 : 0.027;
    ASSERT_EQ(task.targets().size(), total);
    EXPECT_EQ(task.cleaned_count(), 0);
    // The chest is the root of the person's description, the link whose contacts never clean.
    EXPECT_EQ(assets_->humans.rigs[sex].description.links[0].name, "chest");
    const Eigen::Vector3d shoulder = task.landmark(Landmark::kRightShoulder);
    const Eigen::Vector3d elbow = task.landmark(Landmark::kRightElbow);
    const Eigen::Vector3d wrist = task.landmark(Landmark::kRightWrist);
    for (std::size_t t = 0; t < total; ++t) {
      const Eigen::Vector3d& p = task.targets()[t];
      if (t < upper) {
        EXPECT_NEAR(distance_to_line(p, shoulder, elbow), upper_radius, 1e-6) << t;
      } else {
        EXPECT_NEAR(distance_to_line(p, elbow, wrist), fore_radius, 1e-6) << t;
      }
    }
  }
  EXPECT_TRUE(seen[0] && seen[1]);
}

TEST(BedBathingWiping, CleansUncleanedTargetsStrictlyWithinTheRadiusOfAContact) {
  const std::vector<Eigen::Vector3d> targets = {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}};
  std::vector<bool> cleaned(targets.size(), false);
  // One contact 24 mm from target 0, one exactly 25 mm from target 2 (not within), none near 3.
  EXPECT_EQ(clean_targets({{0.024, 0, 0}, {0.2, 0.025, 0}}, targets, 0.025, cleaned), 1);
  EXPECT_EQ(cleaned, (std::vector<bool>{true, false, false, false}));
  // A contact near two targets cleans both; cleaned targets never count twice.
  EXPECT_EQ(clean_targets({{0.05, 0, 0}, {0.15, 0, 0}, {0.001, 0, 0}}, targets, 0.06, cleaned), 2);
  EXPECT_EQ(cleaned, (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(clean_targets({}, targets, 0.025, cleaned), 0);
  std::vector<bool> wrong(3, false);
  EXPECT_THROW(clean_targets({}, targets, 0.025, wrong), std::invalid_argument);
  EXPECT_THROW(clean_targets({}, targets, 0.0, cleaned), std::invalid_argument);
}

// A horizontal arm capsule (r 0.04, 0.3 m) along y at the origin.
FclBody horizontal_arm() {
  LinkDescription arm;
  arm.name = "arm";
  Eigen::Isometry3d along_y = Eigen::Isometry3d::Identity();
  along_y.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  arm.collision.push_back(Shape::capsule(0.04, 0.3, along_y));
  FclBody body(std::make_shared<const FclShapes>(props::single_link_body("arm", arm)));
  body.set_link_poses({Eigen::Isometry3d::Identity()});
  return body;
}

// The wiper's cloth box alone; the tests place it above the arm.
FclBody wiper_cloth_body() {
  return FclBody(
      std::make_shared<const FclShapes>(props::single_link_body("cloth", props::wiper_cloth())));
}

TEST(BedBathingWiping, APatchGivesTheClothsWholeTouchingStripOnACapsuleAndDistanceIsSigned) {
  FclBody arm_body = horizontal_arm(), cloth = wiper_cloth_body();
  Eigen::Isometry3d cloth_pose = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> contacts;

  const ContactPatch patch{0.01, 0.0};
  cloth_pose.translation() = Eigen::Vector3d(0, 0.05, 0.04 + 0.0025 - 0.002);  // 2 mm pressed in
  cloth.set_link_poses({cloth_pose});
  body_contact_points(cloth, arm_body, 8, patch, contacts);
  ASSERT_FALSE(contacts.empty());
  double low = 1.0, high = -1.0;
  for (const Eigen::Vector3d& c : contacts) {
    EXPECT_NEAR(std::hypot(c.x(), c.z()), 0.04, 0.003);  // on the arm (the cloth's edges: inside)
    EXPECT_NEAR(c.y(), 0.05, 0.02 + 1e-9);               // under the cloth (4 cm across y)
    low = std::min(low, c.y());
    high = std::max(high, c.y());
  }
  EXPECT_GT(high - low, 0.03);  // the patch spans the cloth, not one point
  EXPECT_NEAR(signed_body_distance(cloth, arm_body), -0.002, 5e-4);

  cloth_pose.translation().z() = 0.04 + 0.0025 + 0.01;  // 1 cm above the arm
  cloth.set_link_poses({cloth_pose});
  body_contact_points(cloth, arm_body, 8, patch, contacts);
  EXPECT_TRUE(contacts.empty());
  EXPECT_NEAR(signed_body_distance(cloth, arm_body), 0.01, 1e-6);
  EXPECT_THROW(body_contact_points(cloth, arm_body, 0, patch, contacts), std::invalid_argument);
  EXPECT_THROW(body_contact_points(cloth, arm_body, 8, ContactPatch{0.0, 0.0}, contacts),
               std::invalid_argument);
  EXPECT_THROW(body_contact_points(cloth, arm_body, 8, ContactPatch{0.01, -1.0}, contacts),
               std::invalid_argument);
  // Within the gap the cloth 1 cm above the arm touches it.
  body_contact_points(cloth, arm_body, 8, ContactPatch{0.01, 0.011}, contacts);
  EXPECT_FALSE(contacts.empty());
}

TEST(BedBathingWiping, WithoutAPatchOnlyAnOverlapTouchesAndFclGivesOnePointPerShapePair) {
  FclBody arm_body = horizontal_arm(), cloth = wiper_cloth_body();
  Eigen::Isometry3d cloth_pose = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> contacts;

  cloth_pose.translation() = Eigen::Vector3d(0, 0.05, 0.04 + 0.0025 - 0.002);  // 2 mm pressed in
  cloth.set_link_poses({cloth_pose});
  body_contact_points(cloth, arm_body, 8, std::nullopt, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(std::hypot(contacts[0].x(), contacts[0].z()), 0.04, 0.003);  // at the surface
  EXPECT_NEAR(contacts[0].y(), 0.05, 0.02 + 1e-9);                         // under the cloth

  cloth_pose.translation().z() = 0.04 + 0.0025 + 0.0005;  // resting 0.5 mm above: no overlap
  cloth.set_link_poses({cloth_pose});
  body_contact_points(cloth, arm_body, 8, std::nullopt, contacts);
  EXPECT_TRUE(contacts.empty());
  body_contact_points(cloth, arm_body, 8, ContactPatch{}, contacts);  // the 2 mm patch touches
  EXPECT_FALSE(contacts.empty());
}

TEST(BedBathingWiping, ManifoldPointsAreThePersonsSideOfTheClothShapeWithinTheDistance) {
  const int chest = 0, upper_arm = 5;
  auto point = [](int child, double distance, double y, int person_link) {
    ManifoldContact contact;
    contact.child_a = child;
    contact.b.link = person_link;
    contact.distance = distance;
    contact.on_a = Eigen::Vector3d(0, y, 0.05);
    contact.on_b = Eigen::Vector3d(0, y, 0.04);
    return contact;
  };
  const int cloth = props::kWiperClothShape;
  const std::vector<ManifoldContact> tool_person = {
      point(cloth, -0.002, 0.01, upper_arm),      // pressed in: counts
      point(cloth, 0.0009, 0.02, upper_arm),      // resting within the threshold: counts
      point(cloth, 0.0011, 0.03, upper_arm),      // beyond it
      point(cloth - 1, -0.001, 0.04, upper_arm),  // the plate, not the cloth
      point(cloth, -0.002, 0.05, chest),          // bed_bathing.py skips the body's base link
  };
  std::vector<Eigen::Vector3d> contacts;
  manifold_cloth_points(tool_person, cloth, chest, 0.001, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0], Eigen::Vector3d(0, 0.01, 0.04));  // the person's side
  EXPECT_EQ(contacts[1], Eigen::Vector3d(0, 0.02, 0.04));
  manifold_cloth_points({}, cloth, chest, 0.001, contacts);
  EXPECT_TRUE(contacts.empty());
  EXPECT_THROW(manifold_cloth_points(tool_person, cloth, chest, -1e-3, contacts),
               std::invalid_argument);
  // The default is the reference's own predicate, at PyBullet's breaking threshold for the cloth.
  EXPECT_EQ(BedBathingConfig().cloth_contact_source, ClothContactSource::kManifold);
  EXPECT_NEAR(BedBathingConfig().cloth_contact_distance,
              0.02 * Eigen::Vector3d(0.045, 0.02, 0.0025).norm(), 2e-5);
}

TEST(BedBathingReward, TermsAreTheConfigWeightsTimesTheMeasures) {
  const BedBathingConfig config;
  BedBathingMeasures m;
  m.tool_distance = -0.004;
  m.action_norm = 2.0;
  m.targets_cleaned = 3;
  m.end_effector_speed = 0.2;
  m.robot_force = 4.0;
  m.tool_force = 12.0;
  std::vector<RewardTerm> terms;
  bed_bathing_reward_terms(config, m, terms);
  auto term = [&terms](const std::string& name) {
    StepInfo info;
    info.reward_terms = terms;
    return info.term(name);
  };
  EXPECT_DOUBLE_EQ(term("distance"), 0.004);  // -1.0 x signed distance (penetrating)
  EXPECT_DOUBLE_EQ(term("action"), -0.02);    // -0.01 x |a|
  EXPECT_DOUBLE_EQ(term("wiping"), 15.0);     // 5.0 per target
  EXPECT_DOUBLE_EQ(term("preference_velocity"), -0.25 * 0.2);
  EXPECT_DOUBLE_EQ(term("preference_force_nontarget"), -0.01 * 4.0);  // total - tool
  EXPECT_DOUBLE_EQ(term("preference_high_target_force"), -0.05 * 12.0);
  EXPECT_DOUBLE_EQ(term("preference_food_hit"), 0.0);
  m.tool_force = 9.0;  // below the 10 N threshold
  bed_bathing_reward_terms(config, m, terms);
  EXPECT_DOUBLE_EQ(term("preference_high_target_force"), 0.0);
  EXPECT_EQ(terms.size(), 8u);
}

TEST_F(BedBathingTaskTest, SuccessExactlyAtThirtyPercentOfTheTargets) {
  EXPECT_EQ(assets_->config.success_count(129), 39);  // reference §2.3
  EXPECT_EQ(assets_->config.success_count(91), 28);
  BedBathingTask task(assets_);
  Eigen::VectorXd obs;
  task.reset(7, obs);
  const int needed = assets_->config.success_count(static_cast<int>(task.targets().size()));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  StepInfo info;
  // A contact exactly at a target cleans that target alone (neighbours are > 0.025 m apart).
  for (int t = 0; t < needed - 1; ++t) EXPECT_EQ(task.wipe({task.targets()[t]}), 1) << t;
  EXPECT_EQ(task.wipe({task.targets()[0]}), 0);
  task.step(zero, obs, info);
  EXPECT_EQ(task.cleaned_count(), needed - 1);
  EXPECT_EQ(info.counter("targets_cleaned"), needed - 1);  // what the reports count
  EXPECT_EQ(info.counter("targets"), static_cast<double>(task.targets().size()));
  EXPECT_EQ(info.counters.size(), 2u);
  EXPECT_FALSE(info.success);
  EXPECT_EQ(task.wipe({task.targets()[needed - 1]}), 1);
  const double reward = task.step(zero, obs, info);
  EXPECT_TRUE(info.success);
  double sum = 0.0;
  for (const RewardTerm& t : info.reward_terms) sum += t.value;
  EXPECT_DOUBLE_EQ(sum, reward);
  EXPECT_EQ(info.term("wiping"), 0.0);  // cleaned by wipe(), not by this step's contacts
}

TEST_F(BedBathingTaskTest, EpisodesAreBitwiseReproducibleFromTheSeed) {
  auto run = [](BedBathingTask& task, std::uint64_t seed, std::vector<double>& trace) {
    std::mt19937_64 actions(99);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::VectorXd obs, a(7);
    StepInfo info;
    task.reset(seed, obs);
    trace.assign(obs.data(), obs.data() + obs.size());
    for (int t = 0; t < 25; ++t) {
      for (int i = 0; i < 7; ++i) a[i] = unit(actions);
      trace.push_back(task.step(a, obs, info));
      trace.insert(trace.end(), obs.data(), obs.data() + obs.size());
      trace.push_back(info.force_on_human);
    }
  };
  BedBathingTask first(assets_), second(assets_);
  std::vector<double> a, b, c, other;
  run(first, 5, a);
  run(second, 5, b);
  run(first, 5, c);  // the same env again after another episode
  run(second, 6, other);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(double)));
  EXPECT_NE(a, other);
}

TEST(BedBathingImpairment, TremorShakesTheRightArmAndItsTargetsOtherKindsKeepThemStill) {
  for (human_model::ImpairmentKind kind :
       {human_model::ImpairmentKind::kTremor, human_model::ImpairmentKind::kNone}) {
    BedBathingConfig config;
    config.impairments = {kind};
    const auto assets = BedBathingAssets::load(config);
    BedBathingTask task(assets), twin(assets);
    Eigen::VectorXd obs, twin_obs;
    task.reset(1003, obs);
    twin.reset(1003, twin_obs);
    ASSERT_EQ(task.impairment().kind, kind);
    const std::vector<Eigen::Vector3d> targets_at_reset = task.targets();
    const Eigen::Vector3d chest_side = task.landmark(Landmark::kRightShoulder);
    const Eigen::Vector3d waist = task.landmark(Landmark::kWaist);
    const Eigen::Vector3d stomach = task.landmark(Landmark::kStomach);
    StepInfo info;
    std::vector<Eigen::Vector3d> wrist_moves;
    for (int s = 0; s < 4; ++s) {
      const Eigen::Vector3d wrist = task.landmark(Landmark::kRightWrist);
      task.step(Eigen::VectorXd::Zero(7), obs, info);
      twin.step(Eigen::VectorXd::Zero(7), twin_obs, info);
      ASSERT_EQ(obs, twin_obs) << "bitwise deterministic, step " << s;
      wrist_moves.push_back(task.landmark(Landmark::kRightWrist) - wrist);
      // The observation's wrist is the moved wrist.
      EXPECT_LT((obs.segment<3>(O::kWrist) -
                 task.base_placement().base.inverse() * task.landmark(Landmark::kRightWrist))
                    .norm(),
                1e-9);
    }
    if (kind == human_model::ImpairmentKind::kTremor) {
      // A square wave: the wrist swings one way, then back.
      for (const Eigen::Vector3d& move : wrist_moves) EXPECT_GT(move.norm(), 1e-3);
      EXPECT_LT(wrist_moves[1].dot(wrist_moves[2]), 0.0);
      double target_motion = 0.0;
      for (std::size_t t = 0; t < targets_at_reset.size(); ++t) {
        target_motion = std::max(target_motion, (task.targets()[t] - targets_at_reset[t]).norm());
      }
      EXPECT_GT(target_motion, 1e-3);  // the targets are carried with the arm
    } else {
      EXPECT_EQ(task.targets(), targets_at_reset);
      for (const Eigen::Vector3d& move : wrist_moves) EXPECT_EQ(move.norm(), 0.0);
    }
    // The body itself does not move (posing the arm's chain from the settled joint angles
    // reproduces the settled body); the pectoral joints (0-2) move the shoulder a little.
    EXPECT_LT((task.landmark(Landmark::kWaist) - waist).norm(), 1e-9);
    EXPECT_LT((task.landmark(Landmark::kStomach) - stomach).norm(), 1e-9);
    EXPECT_LT((task.landmark(Landmark::kRightShoulder) - chest_side).norm(), 0.05);
  }
}

TEST(BedBathingRegistry, TheTaskIsRegisteredUnderItsName) {
  const std::unique_ptr<Task> task = task_factory("bed_bathing")();
  EXPECT_EQ(task->name(), "bed_bathing");
  EXPECT_EQ(task->observation_size(), 24);
  EXPECT_EQ(task->action_size(), 7);
}

}  // namespace
}  // namespace assistive_sim
