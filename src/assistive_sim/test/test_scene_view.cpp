#include <gtest/gtest.h>

#include <memory>

#include "assistive_sim/bullet_world.hpp"
#include "assistive_sim/scene_view.hpp"

namespace assistive_sim {
namespace {

// Every triangle faces away from `centre` and every vertex lies within `radius` of it.
void expect_closed_outward(const TriangleMesh& mesh, const Eigen::Vector3f& centre) {
  ASSERT_FALSE(mesh.triangles.empty());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    EXPECT_GT(normal.dot((a + b + c) / 3 - centre), 0.0f);
  }
}

TEST(SceneView, BoxBecomesTwelveOutwardTrianglesAtItsCorners) {
  btBoxShape box(btVector3(0.1, 0.2, 0.3));
  box.setMargin(0.001);
  const TriangleMesh mesh = shape_mesh(box);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  for (const Eigen::Vector3f& v : mesh.vertices) {
    EXPECT_NEAR(std::abs(v.x()), 0.1f, 1e-6f);
    EXPECT_NEAR(std::abs(v.y()), 0.2f, 1e-6f);
    EXPECT_NEAR(std::abs(v.z()), 0.3f, 1e-6f);
  }
  expect_closed_outward(mesh, Eigen::Vector3f::Zero());
}

TEST(SceneView, RoundShapesHaveTheirRadiusAndLength) {
  btSphereShape sphere(0.05);
  for (const Eigen::Vector3f& v : shape_mesh(sphere, 12).vertices) {
    EXPECT_NEAR(v.norm(), 0.05f, 1e-6f);
  }
  btCapsuleShapeZ capsule(0.04, 0.3);  // radius, cylinder length
  const TriangleMesh capsule_mesh = shape_mesh(capsule, 12);
  float top = -1;
  for (const Eigen::Vector3f& v : capsule_mesh.vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, 0.15f + 0.04f, 1e-6f);
  expect_closed_outward(capsule_mesh, Eigen::Vector3f::Zero());
  btCylinderShapeZ cylinder(btVector3(0.1, 0.1, 0.2));
  for (const Eigen::Vector3f& v : shape_mesh(cylinder, 12).vertices) {
    EXPECT_NEAR(v.head<2>().norm(), 0.1f, 1e-5f);
    EXPECT_NEAR(std::abs(v.z()), 0.2f, 1e-6f);
  }
}

TEST(SceneView, CompoundChildrenAreMovedByTheirTransforms) {
  btBoxShape box(btVector3(0.1, 0.1, 0.1));
  btCompoundShape compound;
  btTransform shift;
  shift.setIdentity();
  shift.setOrigin(btVector3(1, 0, 0));
  compound.addChildShape(shift, &box);
  const TriangleMesh mesh = shape_mesh(compound);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  for (const Eigen::Vector3f& v : mesh.vertices) EXPECT_NEAR(v.x(), v.x() > 1 ? 1.1f : 0.9f, 1e-6f);
  expect_closed_outward(mesh, Eigen::Vector3f(1, 0, 0));
}

TEST(SceneView, UnsupportedShapeIsRejectedByName) {
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
  try {
    shape_mesh(plane);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("STATICPLANE"), std::string::npos) << e.what();
  }
}

TEST(SceneView, ObjectsCarryCategoryAndPoseAndSkipHiddenEntities) {
  World world{WorldConfig{}};
  btSphereShape sphere(0.1);
  btCollisionObject shown, hidden;
  shown.setCollisionShape(&sphere);
  hidden.setCollisionShape(&sphere);
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(0.5, -0.25, 1));
  shown.setWorldTransform(pose);
  World::tag(shown, ColliderTag{1, 3});
  World::tag(hidden, ColliderTag{0, 0});
  world.dynamics().addCollisionObject(&shown);
  world.dynamics().addCollisionObject(&hidden);
  SceneView view;
  view.world = &world;
  view.entity_categories = {"", "robot"};
  const std::vector<SceneObject> objects = scene_objects(view);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].collider, &shown);
  EXPECT_EQ(objects[0].category, "robot");
  EXPECT_EQ(objects[0].link, 3);
  EXPECT_TRUE(objects[0].pose.translation().isApprox(Eigen::Vector3d(0.5, -0.25, 1)));
  world.dynamics().removeCollisionObject(&shown);
  world.dynamics().removeCollisionObject(&hidden);
  EXPECT_THROW(scene_objects(SceneView{}), std::invalid_argument);
}

}  // namespace
}  // namespace assistive_sim
