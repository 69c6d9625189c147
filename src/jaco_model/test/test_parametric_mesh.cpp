#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "jaco_model/parametric_mesh.hpp"

namespace {

using Eigen::Vector3d;

// Signed volume by the divergence theorem: positive when every triangle faces outwards.
double signed_volume(const jaco_model::Mesh& mesh) {
  double volume = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    volume += mesh.vertices.col(mesh.triangles(0, t))
                  .dot(mesh.vertices.col(mesh.triangles(1, t))
                           .cross(mesh.vertices.col(mesh.triangles(2, t)))) /
              6.0;
  return volume;
}

// Closed and consistently oriented: every directed edge appears once and its reverse once.
bool is_closed_and_oriented(const jaco_model::Mesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) ++edges[{mesh.triangles(k, t), mesh.triangles((k + 1) % 3, t)}];
  for (const auto& [edge, count] : edges)
    if (count != 1 || edges.count({edge.second, edge.first}) == 0) return false;
  return true;
}

// Area of a regular polygon of n sides inscribed in a circle of radius r.
double polygon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * M_PI / n);
}

TEST(ParametricMesh, CylinderIsClosedOutwardAndHasItsVolumeAndBounds) {
  const jaco_model::Mesh mesh =
      jaco_model::make_cylinder(Vector3d(0, 0, 0), Vector3d(0, 0, 2), 0.5, 24);
  EXPECT_TRUE(is_closed_and_oriented(mesh));
  EXPECT_NEAR(signed_volume(mesh), polygon_area(0.5, 24) * 2, 1e-12);
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  EXPECT_NEAR(box.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(box.max().z(), 2.0, 1e-12);
  EXPECT_NEAR(box.max().x(), 0.5, 1e-12);
}

TEST(ParametricMesh, TiltedCapsuleIsClosedOutwardAndNearTheAnalyticVolume) {
  const Vector3d from(0.1, 0.2, 0.3), to(0.4, -0.2, 0.5);
  const double radius = 0.05;
  const jaco_model::Mesh mesh = jaco_model::make_capsule(from, to, radius, 64, 16);
  EXPECT_TRUE(is_closed_and_oriented(mesh));
  const double length = (to - from).norm();
  const double exact = M_PI * radius * radius * length + 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  EXPECT_NEAR(signed_volume(mesh), exact, 0.01 * exact);
  // Every vertex lies at the radius from the axis segment.
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const Vector3d p = mesh.vertices.col(v);
    const double s = std::clamp((p - from).dot(to - from) / (length * length), 0.0, 1.0);
    EXPECT_NEAR((p - (from + s * (to - from))).norm(), radius, 1e-12);
  }
}

TEST(ParametricMesh, BoxIsClosedOutwardWithExactVolume) {
  const jaco_model::Mesh mesh = jaco_model::make_box(Vector3d(1, 2, 3), Vector3d(0.2, 0.4, 0.6));
  EXPECT_TRUE(is_closed_and_oriented(mesh));
  EXPECT_NEAR(signed_volume(mesh), 0.2 * 0.4 * 0.6, 1e-12);
  EXPECT_TRUE(mesh.bounding_box().min().isApprox(Vector3d(0.9, 1.8, 2.7)));
}

TEST(ParametricMesh, DegenerateShapesAreRejected) {
  EXPECT_THROW(jaco_model::make_cylinder(Vector3d::Zero(), Vector3d::Zero(), 1.0),
               std::invalid_argument);
  EXPECT_THROW(jaco_model::make_cylinder(Vector3d::Zero(), Vector3d::UnitX(), 0.0),
               std::invalid_argument);
  EXPECT_THROW(jaco_model::make_capsule(Vector3d::Zero(), Vector3d::UnitX(), 1.0, 2),
               std::invalid_argument);
  EXPECT_THROW(jaco_model::make_capsule(Vector3d::Zero(), Vector3d::UnitX(), 1.0, 8, 0),
               std::invalid_argument);
  EXPECT_THROW(jaco_model::make_box(Vector3d::Zero(), Vector3d(1, 0, 1)), std::invalid_argument);
}

}  // namespace
