#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "human_model/bathing_targets.hpp"
#include "human_model/body.hpp"

namespace {

using human_model::Body;
using human_model::BodyParams;
using human_model::Sex;

int count_on(const Body& body, int link) {
  int n = 0;
  for (const auto& t : body.bathing_targets) n += t.link == link;
  return n;
}

/// Distance from `p` to the segment a-b.
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

}  // namespace

TEST(BathingTargets, CountsAre129ForTheMaleAnd91ForTheFemaleBody) {
  const Body male = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  const Body female = human_model::build_body(BodyParams{Sex::kFemale, 1.0, 1.0});
  EXPECT_EQ(male.bathing_targets.size(), 129u);
  EXPECT_EQ(count_on(male, human_model::link::kRightUpperArm), 81);
  EXPECT_EQ(count_on(male, human_model::link::kRightForearm), 48);
  EXPECT_EQ(female.bathing_targets.size(), 91u);
  EXPECT_EQ(count_on(female, human_model::link::kRightUpperArm), 56);
  EXPECT_EQ(count_on(female, human_model::link::kRightForearm), 35);
}

TEST(BathingTargets, EveryTargetLiesOnItsLinksCapsuleSurface) {
  for (Sex sex : {Sex::kMale, Sex::kFemale}) {
    const Body body = human_model::build_body(BodyParams{sex, 1.2, 0.9});
    for (const auto& target : body.bathing_targets) {
      const auto& shape = body.links[target.link].shapes.front();
      const auto& capsule = std::get<human_model::Capsule>(shape.geometry);
      const Eigen::Vector3d a = shape.origin * Eigen::Vector3d(0, 0, capsule.length / 2);
      const Eigen::Vector3d b = shape.origin * Eigen::Vector3d(0, 0, -capsule.length / 2);
      EXPECT_NEAR(segment_distance(target.position, a, b), capsule.radius, 1e-12);
    }
  }
}

TEST(BathingTargets, FirstPointFollowsTheReferenceOrientation) {
  // util.capsule_points with axis -z: ortho (0, -1, 0), normal (-1, 0, 0); first ring at L/(n+1).
  const auto points = human_model::capsule_surface_points(
      Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -0.279), 0.043, 0.03);
  ASSERT_EQ(points.size(), 81u);
  EXPECT_TRUE(points[0].isApprox(Eigen::Vector3d(0, -0.043, -0.279 / 10)));
  const double step = 0.03 / 0.043;
  EXPECT_TRUE(points[1].isApprox(
      Eigen::Vector3d(-0.043 * std::sin(step), -0.043 * std::cos(step), -0.0279), 1e-12));
}

TEST(BathingTargets, PointsOnAnyAxisKeepRadiusAndSpacing) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d p1(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d p2 =
        p1 + Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
    const double radius = 0.02 + 0.05 * (coordinate(rng) + 1.0);
    const auto points = human_model::capsule_surface_points(p1, p2, radius, 0.03);
    const int rings = static_cast<int>((p2 - p1).norm() / 0.03);
    const int per_ring = static_cast<int>(2 * 3.14159265358979323846 * radius / 0.03);
    ASSERT_EQ(static_cast<int>(points.size()), rings * per_ring);
    for (size_t i = 0; i < points.size(); ++i) {
      EXPECT_NEAR(segment_distance(points[i], p1, p2), radius, 1e-12);
      if (i % per_ring != 0) {  // neighbours on a ring are one chord of angle 0.03 / r apart
        EXPECT_NEAR((points[i] - points[i - 1]).norm(), 2 * radius * std::sin(0.015 / radius),
                    1e-12);
      }
    }
  }
}

TEST(BathingTargets, DegenerateInputIsRejected) {
  EXPECT_THROW(human_model::capsule_surface_points(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                   0.05, 0.03),
               std::invalid_argument);
  EXPECT_THROW(human_model::capsule_surface_points(Eigen::Vector3d::Zero(),
                                                   Eigen::Vector3d::UnitZ(), -0.05, 0.03),
               std::invalid_argument);
}
