#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "jaco_model/mesh_io.hpp"
#include "jaco_model/parametric_mesh.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using jaco_model::test_support::TemporaryPath;
using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(MeshIo, WrittenObjLoadsBackWithItsPartsAndScale) {
  jaco_model::Mesh mesh;
  mesh.append(jaco_model::make_box(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(1, 2, 1)), "block");
  mesh.append(jaco_model::make_cylinder({0, 0, 1}, {0, 0, 2}, 0.25, 16), "post");
  const TemporaryPath file("round_trip.obj");
  const std::string& path = file.str();
  jaco_model::write_obj(mesh, path, "round trip\nsecond comment line");
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const jaco_model::Mesh loaded = jaco_model::load_mesh(path);
  EXPECT_EQ(loaded.triangle_count(), mesh.triangle_count());
  EXPECT_TRUE(loaded.bounding_box().isApprox(mesh.bounding_box(), 1e-6));
  ASSERT_EQ(loaded.parts.size(), 2u);
  EXPECT_EQ(loaded.parts[0].name, "block");
  EXPECT_EQ(loaded.parts[1].name, "post");
  EXPECT_EQ(loaded.parts[1].triangle_count, mesh.parts[1].triangle_count);

  const jaco_model::Mesh scaled = jaco_model::load_mesh(path, Eigen::Vector3d(0.5, 2.0, 0.1));
  EXPECT_TRUE(scaled.bounding_box().max().isApprox(Eigen::Vector3d(0.25, 2.0, 0.2), 1e-6));
}

TEST(MeshIo, MeshWithoutPartsIsWrittenAsOneGroupAndBadPartsAreRejected) {
  jaco_model::Mesh mesh = jaco_model::make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  mesh.parts.clear();
  const TemporaryPath file("no_parts.obj");
  jaco_model::write_obj(mesh, file.str(), "no parts");
  EXPECT_EQ(jaco_model::load_mesh(file.str()).triangle_count(), 12);
  mesh.parts.push_back({"half", 0, 6});
  EXPECT_THAT([&] { jaco_model::write_obj(mesh, file.str(), "half"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("parts cover 6 of 12")));
}

TEST(MeshIo, MirroringScaleKeepsTrianglesFacingOutwards) {
  const TemporaryPath file("mirror.obj");
  const std::string& path = file.str();
  jaco_model::write_obj(jaco_model::make_box(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Ones()),
                        path, "mirror");
  const jaco_model::Mesh mirrored = jaco_model::load_mesh(path, Eigen::Vector3d(-1, 1, 1));
  double volume = 0.0;
  for (int t = 0; t < mirrored.triangle_count(); ++t)
    volume += mirrored.vertices.col(mirrored.triangles(0, t))
                  .dot(mirrored.vertices.col(mirrored.triangles(1, t))
                           .cross(mirrored.vertices.col(mirrored.triangles(2, t))));
  EXPECT_NEAR(volume / 6.0, 1.0, 1e-6);
}

TEST(MeshIo, MissingFileNamesTheFile) {
  EXPECT_THAT([] { jaco_model::load_mesh("/nonexistent/spoon.obj"); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("/nonexistent/spoon.obj"), HasSubstr("not found"))));
}

TEST(MeshIo, FileAssimpCannotReadNamesTheFileAndAssimpsReason) {
  const TemporaryPath file("not_a_mesh.stl");
  const std::string& path = file.str();
  std::ofstream(path) << "solid broken\n facet normal 0 0 1\n outer loop\n vertex 0 0\n";
  EXPECT_THAT([&] { jaco_model::load_mesh(path); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr(path), HasSubstr("assimp cannot read it"))));
}

TEST(MeshIo, MeshWithoutTrianglesIsRejected) {
  const TemporaryPath file("points.obj");
  const std::string& path = file.str();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nl 1 2\n";
  EXPECT_THAT([&] { jaco_model::load_mesh(path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(path)));
}

TEST(MeshIo, BadScaleIsRejected) {
  const TemporaryPath file("scale.obj");
  const std::string& path = file.str();
  jaco_model::write_obj(jaco_model::make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
                        path, "scale");
  EXPECT_THAT([&] { jaco_model::load_mesh(path, Eigen::Vector3d(1, 0, 1)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("scale")));
}

TEST(MeshIo, EveryJacoMeshLoadsAndSpansItsLink) {
  const jaco_model::Model& model = jaco_model::test_support::jaco();
  const double max_radius = 0.045;  // the hand; every other link is thinner
  int checked = 0;
  for (const jaco_model::Link& link : model.links) {
    if (link.visuals.empty()) continue;
    SCOPED_TRACE(link.name);
    const jaco_model::Mesh mesh = jaco_model::load_mesh(link.visuals[0].mesh_path);
    // OBJ files hold 6 decimals and assimp floats.
    const Eigen::AlignedBox3d box(mesh.bounding_box().min().array() - 1e-5,
                                  mesh.bounding_box().max().array() + 1e-5);
    // The link's own joint and the joints of its children with geometry lie inside the mesh box.
    Eigen::AlignedBox3d joints(Eigen::Vector3d::Zero());
    for (int child : link.child_joints) {
      const jaco_model::Joint& joint = model.joints[child];
      if (model.links[joint.child_link].visuals.empty()) continue;
      joints.extend(joint.origin.translation());
    }
    EXPECT_TRUE(box.contains(joints)) << box.min().transpose() << " / " << box.max().transpose();
    // ...and the box is no larger than those joints padded by the link's radius.
    EXPECT_TRUE((box.sizes() - joints.sizes()).maxCoeff() <= 2 * max_radius + 1e-4);
    EXPECT_GT(box.sizes().minCoeff(), 0.015);  // solid, not a sheet
    ++checked;
  }
  EXPECT_EQ(checked, 14);
  // Exact sizes of the base (a 84 mm cylinder up to joint 1) and the upper arm tube (link 3).
  const Eigen::AlignedBox3d base =
      jaco_model::load_mesh(model.links[model.link_id("j2s7s300_link_base")].visuals[0].mesh_path)
          .bounding_box();
  EXPECT_TRUE(base.min().isApprox(Eigen::Vector3d(-0.042, -0.042, 0.0), 1e-3));
  EXPECT_TRUE(base.max().isApprox(Eigen::Vector3d(0.042, 0.042, 0.15675), 1e-3));
  const Eigen::AlignedBox3d upper_arm =
      jaco_model::load_mesh(model.links[model.link_id("j2s7s300_link_3")].visuals[0].mesh_path)
          .bounding_box();
  EXPECT_NEAR(upper_arm.min().z(), -0.205 - 0.040, 1e-4);
  EXPECT_NEAR(upper_arm.max().z(), 0.0, 1e-6);
  EXPECT_NEAR(upper_arm.sizes().x(), 0.080, 1e-4);
}

}  // namespace
