#include <gtest/gtest.h>

#include "jaco_model/mesh.hpp"
#include "jaco_model/parametric_mesh.hpp"

namespace {

TEST(Mesh, BoundingBoxSpansTheVertices) {
  jaco_model::Mesh mesh;
  EXPECT_TRUE(mesh.bounding_box().isEmpty());
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0, 1, -2,  //
      3, -1, 0,               //
      0.5, 0, 4;
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  EXPECT_EQ(box.min(), Eigen::Vector3d(-2, -1, 0));
  EXPECT_EQ(box.max(), Eigen::Vector3d(1, 3, 4));
}

TEST(Mesh, AppendOffsetsIndicesMovesVerticesAndRecordsTheParts) {
  const jaco_model::Mesh box =
      jaco_model::make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  jaco_model::Mesh mesh;
  mesh.append(box, "first");
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() << 10, 0, 0;
  mesh.append(box, "second", shift);
  EXPECT_EQ(mesh.vertex_count(), 16);
  EXPECT_EQ(mesh.triangle_count(), 24);
  ASSERT_EQ(mesh.parts.size(), 2u);
  EXPECT_EQ(mesh.parts[1].name, "second");
  EXPECT_EQ(mesh.parts[1].first_triangle, 12);
  EXPECT_EQ(mesh.parts[1].triangle_count, 12);
  EXPECT_EQ(mesh.triangles.rightCols(12).minCoeff(), 8);
  EXPECT_DOUBLE_EQ(mesh.bounding_box().max().x(), 10.5);
}

}  // namespace
