#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <human_model/joint_index.hpp>

#include "assistive_sim/impairment.hpp"

namespace assistive_sim {
namespace {

using human_model::ImpairmentKind;

class ImpairmentTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { rig_ = new HumanRig(HumanRig::load(human_model::Sex::kMale)); }
  static void TearDownTestSuite() {
    delete rig_;
    rig_ = nullptr;
  }
  static std::vector<int> head() {
    return {human_model::kHeadJoints.begin(), human_model::kHeadJoints.end()};
  }
  static HumanRig* rig_;
};
HumanRig* ImpairmentTest::rig_ = nullptr;

TEST_F(ImpairmentTest, DefaultIsAssistiveGymsRandomOverAllFourKinds) {
  const std::vector<ImpairmentKind> kinds = all_impairments();
  ASSERT_EQ(kinds.size(), 4u);
  EXPECT_EQ(kinds[0], ImpairmentKind::kNone);
  EXPECT_EQ(kinds[3], ImpairmentKind::kTremor);
  int seen[4] = {0, 0, 0, 0};
  std::mt19937_64 rng(5);
  for (int e = 0; e < 400; ++e) {
    ++seen[static_cast<int>(draw_episode_impairment(*rig_, kinds, head(), rng).impairment.kind)];
  }
  for (int count : seen) EXPECT_GT(count, 60);  // 100 expected each
}

TEST_F(ImpairmentTest, DrawIsSeededAndLimitsAreScaledOnlyForTheLimitsKind) {
  std::mt19937_64 a(11), b(11);
  const EpisodeImpairment first = draw_episode_impairment(*rig_, {ImpairmentKind::kLimits},
                                                          head(), a);
  const EpisodeImpairment second = draw_episode_impairment(*rig_, {ImpairmentKind::kLimits},
                                                           head(), b);
  EXPECT_EQ(first.impairment.limit_scale, second.impairment.limit_scale);
  const double scale = first.impairment.limit_scale;
  EXPECT_GE(scale, 0.5);
  EXPECT_LE(scale, 1.0);
  const int neck = human_model::kHeadJoints[0];
  EXPECT_DOUBLE_EQ(first.limits.lower[neck], scale * rig_->limits.lower[neck]);
  EXPECT_DOUBLE_EQ(first.limits.upper[neck], scale * rig_->limits.upper[neck]);

  std::mt19937_64 c(11);
  const EpisodeImpairment tremor = draw_episode_impairment(*rig_, {ImpairmentKind::kTremor},
                                                           head(), c);
  EXPECT_EQ(tremor.limits.lower, rig_->limits.lower);
  EXPECT_EQ(tremor.limits.upper, rig_->limits.upper);
  ASSERT_EQ(tremor.impairment.tremor_amplitudes.size(), 4);
  EXPECT_LE(tremor.impairment.tremor_amplitudes.cwiseAbs().maxCoeff(), 20.0 * M_PI / 180);
}

TEST_F(ImpairmentTest, TremorFollowsTheMotorResponseTowardTheSquareWave) {
  std::mt19937_64 rng(3);
  const EpisodeImpairment tremor = draw_episode_impairment(*rig_, {ImpairmentKind::kTremor},
                                                           head(), rng);
  human_model::Configuration rest;  // every joint 0, inside the limits
  const double kp = 0.025;
  TremorMotion motion(tremor, rest, kp, 4);
  ASSERT_TRUE(motion.active());
  human_model::Configuration pose = rest;
  motion.advance(pose);  // before the first step the targets are the rest pose
  EXPECT_EQ(pose.q, rest.q);

  const Eigen::VectorXd& amplitude = tremor.impairment.tremor_amplitudes;
  const double closing = 1 - std::pow(1 - kp, 4);
  motion.set_targets(1);  // odd: rest - amplitude
  for (int s = 0; s < 5; ++s) motion.advance(pose);
  const double after_five = 1 - std::pow(1 - closing, 5);
  // The targets rest -+ amplitude, clamped to the limits.
  const auto target = [&tremor, &amplitude](int i, double sign) {
    const int j = human_model::kHeadJoints[i];
    return std::clamp(sign * amplitude[i], tremor.limits.lower[j], tremor.limits.upper[j]);
  };
  for (int i = 0; i < 4; ++i) {
    const int j = human_model::kHeadJoints[i];
    EXPECT_NEAR(pose.q[j], target(i, -1) * after_five, 1e-12) << "joint " << j;
  }
  motion.set_targets(2);  // even: rest + amplitude, the head swings back
  const Eigen::VectorXd before = pose.q;
  motion.advance(pose);
  for (int i = 0; i < 4; ++i) {
    const int j = human_model::kHeadJoints[i];
    EXPECT_NEAR(pose.q[j], before[j] + closing * (target(i, 1) - before[j]), 1e-12);
  }
  // Only the tremor joints move.
  for (int j = 0; j < human_model::kNumJoints; ++j) {
    if (j < human_model::kHeadJoints.front() || j > human_model::kHeadJoints.back()) {
      EXPECT_EQ(pose.q[j], 0.0);
    }
  }
}

TEST_F(ImpairmentTest, TremorTargetsAndJointsStayWithinTheLimits) {
  std::mt19937_64 rng(8);
  EpisodeImpairment tremor = draw_episode_impairment(*rig_, {ImpairmentKind::kTremor}, head(),
                                                     rng);
  const int j = human_model::kHeadJoints[0];
  const int i = 0;
  tremor.impairment.tremor_amplitudes[i] = 0.3;
  tremor.limits.upper[j] = 0.1;  // the +0.3 target lies beyond the limit
  tremor.limits.lower[j] = -1.0;
  human_model::Configuration pose;
  TremorMotion motion(tremor, pose, 1.0, 1);  // kp 1: the joint reaches the target
  motion.set_targets(2);
  motion.advance(pose);
  EXPECT_DOUBLE_EQ(pose.q[j], 0.1);
  motion.set_targets(3);
  motion.advance(pose);
  EXPECT_DOUBLE_EQ(pose.q[j], -0.3);
}

TEST_F(ImpairmentTest, OtherKindsDoNotMoveThePerson) {
  for (ImpairmentKind kind :
       {ImpairmentKind::kNone, ImpairmentKind::kLimits, ImpairmentKind::kWeakness}) {
    std::mt19937_64 rng(2);
    const EpisodeImpairment impairment = draw_episode_impairment(*rig_, {kind}, head(), rng);
    human_model::Configuration pose;
    TremorMotion motion(impairment, pose, 0.025, 1);
    EXPECT_FALSE(motion.active()) << human_model::to_string(kind);
    motion.set_targets(1);
    motion.advance(pose);
    EXPECT_TRUE(pose.q.isZero(0.0));
  }
}

TEST_F(ImpairmentTest, BadMotorParametersAreRejected) {
  std::mt19937_64 rng(1);
  const EpisodeImpairment tremor = draw_episode_impairment(*rig_, {ImpairmentKind::kTremor},
                                                           head(), rng);
  const human_model::Configuration pose;
  EXPECT_THROW(TremorMotion(tremor, pose, -0.1, 1), std::invalid_argument);
  EXPECT_THROW(TremorMotion(tremor, pose, 1.5, 1), std::invalid_argument);
  EXPECT_THROW(TremorMotion(tremor, pose, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(draw_episode_impairment(*rig_, {}, head(), rng), std::invalid_argument);
}

}  // namespace
}  // namespace assistive_sim
