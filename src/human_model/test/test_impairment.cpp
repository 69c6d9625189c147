#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "human_model/impairment.hpp"
#include "human_model/joint_index.hpp"

namespace {

using human_model::Impairment;
using human_model::ImpairmentKind;
using human_model::ImpairmentRequest;

constexpr double kPi = 3.14159265358979323846;

ImpairmentRequest request_for(const std::vector<int>& joints,
                              std::vector<ImpairmentKind> choices = {}) {
  ImpairmentRequest request;
  request.controllable_joints = joints;
  if (!choices.empty()) request.choices = std::move(choices);
  return request;
}

const std::vector<int> kHead(human_model::kHeadJoints.begin(), human_model::kHeadJoints.end());
const std::vector<int> kArm(human_model::kRightArmJoints.begin(),
                            human_model::kRightArmJoints.end());

Impairment draw(const ImpairmentRequest& request, uint64_t seed) {
  std::mt19937_64 rng(seed);
  return human_model::draw_impairment(request, rng);
}

}  // namespace

TEST(Impairment, SameSeedGivesTheSameImpairment) {
  for (uint64_t seed = 0; seed < 30; ++seed) {
    const Impairment a = draw(request_for(kHead), seed), b = draw(request_for(kHead), seed);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.limit_scale, b.limit_scale);
    EXPECT_EQ(a.strength, b.strength);
    EXPECT_EQ(a.tremor_amplitudes, b.tremor_amplitudes);
  }
}

TEST(Impairment, RandomDrawsEveryKindWithOnlyItsOwnNumbers) {
  std::set<ImpairmentKind> seen;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Impairment i = draw(request_for(kArm), seed);
    seen.insert(i.kind);
    EXPECT_EQ(i.tremor_joints, kArm);
    ASSERT_EQ(i.tremor_amplitudes.size(), 10);
    if (i.kind == ImpairmentKind::kLimits) {
      EXPECT_GE(i.limit_scale, 0.5);
      EXPECT_LT(i.limit_scale, 1.0);
    } else {
      EXPECT_EQ(i.limit_scale, 1.0);
    }
    if (i.kind == ImpairmentKind::kWeakness) {
      EXPECT_GE(i.strength, 0.25);
      EXPECT_LT(i.strength, 1.0);
    } else {
      EXPECT_EQ(i.strength, 1.0);
    }
    if (i.kind != ImpairmentKind::kTremor) {
      EXPECT_TRUE(i.tremor_amplitudes.isZero());
    }
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST(Impairment, NoTremorChoicesNeverTremble) {
  const auto request = request_for(
      kArm, {ImpairmentKind::kNone, ImpairmentKind::kLimits, ImpairmentKind::kWeakness});
  for (uint64_t seed = 0; seed < 100; ++seed) {
    EXPECT_NE(draw(request, seed).kind, ImpairmentKind::kTremor);
  }
}

TEST(Impairment, TremorAmplitudeIs20DegreesForTheHeadAnd10ForTheArm) {
  double head_max = 0.0, arm_max = 0.0;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const Impairment head = draw(request_for(kHead, {ImpairmentKind::kTremor}), seed);
    const Impairment arm = draw(request_for(kArm, {ImpairmentKind::kTremor}), seed);
    EXPECT_EQ(head.kind, ImpairmentKind::kTremor);
    head_max = std::max(head_max, head.tremor_amplitudes.cwiseAbs().maxCoeff());
    arm_max = std::max(arm_max, arm.tremor_amplitudes.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(head_max, 20 * kPi / 180);
  EXPECT_GT(head_max, 18 * kPi / 180);
  EXPECT_LE(arm_max, 10 * kPi / 180);
  EXPECT_GT(arm_max, 9 * kPi / 180);
}

TEST(Impairment, TremorFlipsSignEveryControlStepStartingNegative) {
  const Impairment tremor = draw(request_for(kHead, {ImpairmentKind::kTremor}), 5);
  const Eigen::VectorXd rest = Eigen::VectorXd::LinSpaced(4, -0.2, 0.3);
  EXPECT_TRUE(
      human_model::tremor_targets(tremor, rest, 1).isApprox(rest - tremor.tremor_amplitudes));
  EXPECT_TRUE(
      human_model::tremor_targets(tremor, rest, 2).isApprox(rest + tremor.tremor_amplitudes));
  EXPECT_TRUE(
      human_model::tremor_targets(tremor, rest, 199).isApprox(rest - tremor.tremor_amplitudes));
  const Impairment none = draw(request_for(kHead, {ImpairmentKind::kNone}), 5);
  EXPECT_EQ(human_model::tremor_targets(none, rest, 1), rest);
  EXPECT_THAT([&] { human_model::tremor_targets(tremor, Eigen::VectorXd::Zero(3), 1); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("expected 4 (tremor joints), got 3")));
}

TEST(Impairment, BadRequestsAreRejected) {
  std::mt19937_64 rng(1);
  ImpairmentRequest empty = request_for(kHead);
  empty.choices.clear();
  EXPECT_THROW(human_model::draw_impairment(empty, rng), std::invalid_argument);
  EXPECT_THROW(human_model::draw_impairment(request_for({42}), rng), std::invalid_argument);
  EXPECT_EQ(human_model::parse_impairment_kind("tremor"), ImpairmentKind::kTremor);
  EXPECT_THAT([] { human_model::parse_impairment_kind("dizzy"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("got 'dizzy'")));
}
