#include <gtest/gtest.h>

#include "assistive_sim/collision_queries.hpp"

namespace assistive_sim {
namespace {

std::shared_ptr<const FclShapes> box_shapes(const Eigen::Vector3d& size) {
  BodyDescription body;
  body.name = "box";
  LinkDescription link;
  link.name = "box";
  link.collision.push_back(Shape::box(size, Eigen::Isometry3d::Identity()));
  body.links.push_back(link);
  return std::make_shared<const FclShapes>(body);
}

FclBody posed(std::shared_ptr<const FclShapes> shapes, const Eigen::Vector3d& at) {
  FclBody body(std::move(shapes));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = at;
  body.set_link_poses({pose});
  return body;
}

TEST(CollisionQueries, ParticlePredicatesFireExactlyAtTheirThresholds) {
  const FclBody container = posed(box_shapes(Eigen::Vector3d(0.02, 0.02, 0.02)), {0, 0, 0});
  const FclBody human = posed(box_shapes(Eigen::Vector3d(0.2, 0.2, 0.2)), {1.0, 0, 0});
  const Eigen::Vector3d mouth(0.5, 0.0, 0.0);
  // Particle r = 0.005; the container's face is at x = 0.01, the human's at x = 0.9.
  const std::vector<Eigen::Vector3d> centres = {
      mouth + Eigen::Vector3d(0, 0.0299, 0),  // in the mouth
      mouth + Eigen::Vector3d(0, 0.0301, 0),  // not in the mouth, far from the container: spilled
      {0.01 + 0.005 + 0.0999, 0, 0},          // surface distance 0.0999: kept
      {0.01 + 0.005 + 0.1001, 0, 0},          // surface distance 0.1001: spilled
      {0.9 - 0.0049, 0, 0},                   // overlaps the human by 0.1 mm
      {0.9 - 0.0051, 0, 0},                   // 0.1 mm clear of the human
  };
  ParticleRequest request;
  request.centres = &centres;
  request.target = mouth;
  request.container = &container;
  request.human = &human;
  ParticleResult result;
  query_particles(request, result);
  EXPECT_TRUE(result.at_target[0]);
  EXPECT_FALSE(result.spilled[0]);
  EXPECT_FALSE(result.at_target[1]);
  EXPECT_TRUE(result.spilled[1]);
  EXPECT_FALSE(result.spilled[2]);
  EXPECT_TRUE(result.spilled[3]);
  EXPECT_TRUE(result.touching_human[4]);
  EXPECT_FALSE(result.touching_human[5]);
  EXPECT_FALSE(result.touching_human[0]);
}

TEST(CollisionQueries, HeldParticlesAreNeitherAtTheTargetNorSpilledButCanTouchTheHuman) {
  const FclBody container = posed(box_shapes(Eigen::Vector3d(0.02, 0.02, 0.02)), {0, 0, 0});
  const FclBody human = posed(box_shapes(Eigen::Vector3d(0.2, 0.2, 0.2)), {1.0, 0, 0});
  const Eigen::Vector3d mouth(0.5, 0.0, 0.0);
  const std::vector<Eigen::Vector3d> centres = {mouth, {5, 0, 0}, {0.9, 0, 0}, mouth};
  const std::vector<bool> held = {true, true, true, false};
  ParticleRequest request;
  request.centres = &centres;
  request.target = mouth;
  request.container = &container;
  request.human = &human;
  request.held = &held;
  ParticleResult result;
  query_particles(request, result);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(result.at_target[i]) << i;
    EXPECT_FALSE(result.spilled[i]) << i;
  }
  EXPECT_TRUE(result.touching_human[2]);
  EXPECT_TRUE(result.at_target[3]);
  const std::vector<bool> short_held = {true};
  request.held = &short_held;
  EXPECT_THROW(query_particles(request, result), std::invalid_argument);
}

TEST(CollisionQueries, UntrackedParticlesReadFalse) {
  const FclBody container = posed(box_shapes(Eigen::Vector3d(0.02, 0.02, 0.02)), {0, 0, 0});
  const std::vector<Eigen::Vector3d> centres = {{5, 0, 0}, {5, 0, 0}};
  const std::vector<bool> tracked = {true, false};
  ParticleRequest request;
  request.centres = &centres;
  request.tracked = &tracked;
  request.container = &container;
  ParticleResult result;
  query_particles(request, result);
  EXPECT_TRUE(result.spilled[0]);
  EXPECT_FALSE(result.spilled[1]);
}

TEST(CollisionQueries, BodiesCollideOnlyWhenTheyOverlapAndEnabled) {
  auto shapes = box_shapes(Eigen::Vector3d(0.1, 0.1, 0.1));
  FclBody a = posed(shapes, {0, 0, 0});
  const FclBody touching = posed(shapes, {0.099, 0, 0});
  const FclBody apart = posed(shapes, {0.101, 0, 0});
  BodyCollisionRequest request;
  request.a = &a;
  BodyCollisionResult result;
  request.b = &touching;
  EXPECT_TRUE(collide_bodies(request, result));
  EXPECT_EQ(result.link_a, 0);
  request.b = &apart;
  EXPECT_FALSE(collide_bodies(request, result));
  a.set_link_enabled(0, false);
  request.b = &touching;
  EXPECT_FALSE(collide_bodies(request, result));
}

TEST(CollisionQueries, MissingBodiesAreRejected) {
  BodyCollisionRequest request;
  BodyCollisionResult result;
  EXPECT_THROW(collide_bodies(request, result), std::invalid_argument);
  ParticleRequest particles;
  ParticleResult out;
  EXPECT_THROW(query_particles(particles, out), std::invalid_argument);
}

}  // namespace
}  // namespace assistive_sim
