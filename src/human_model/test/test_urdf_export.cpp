#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <set>
#include <sstream>

#include "human_model/body.hpp"
#include "human_model/urdf_export.hpp"

namespace {

using human_model::Body;
using human_model::BodyParams;
using human_model::Sex;

urdf::ModelInterfaceSharedPtr parse(const Body& body) {
  const auto model = urdf::parseURDF(human_model::to_urdf(body));
  EXPECT_TRUE(model);
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .toRotationMatrix();
  return t;
}

}  // namespace

TEST(UrdfExport, ParsesWithJointsNamesAxesAndLimitsOfTheBody) {
  for (Sex sex : {Sex::kMale, Sex::kFemale}) {
    const Body body = human_model::build_body(BodyParams{sex, 1.0, 1.0});
    const auto model = parse(body);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->getName(), std::string("human_") + human_model::to_string(sex));
    EXPECT_EQ(model->getRoot()->name, "chest");
    EXPECT_EQ(model->links_.size(), 43u);
    ASSERT_EQ(model->joints_.size(), 42u);
    int revolute = 0;
    for (int j = 0; j < human_model::kNumJoints; ++j) {
      const auto& joint = body.joints[j];
      const auto parsed = model->getJoint(joint.name);
      ASSERT_TRUE(parsed) << joint.name;
      EXPECT_EQ(parsed->parent_link_name, body.link(joint.parent).name);
      EXPECT_EQ(parsed->child_link_name, body.links[j].name);
      EXPECT_TRUE(to_isometry(parsed->parent_to_joint_origin_transform)
                      .translation()
                      .isApprox(joint.origin, 1e-12) ||
                  joint.origin.isZero());
      if (joint.type == human_model::JointType::kFixed) {
        EXPECT_EQ(parsed->type, urdf::Joint::FIXED);
        continue;
      }
      ++revolute;
      EXPECT_EQ(parsed->type, urdf::Joint::REVOLUTE);
      EXPECT_TRUE(
          Eigen::Vector3d(parsed->axis.x, parsed->axis.y, parsed->axis.z).isApprox(joint.axis));
      ASSERT_TRUE(parsed->limits);
      EXPECT_NEAR(parsed->limits->lower, joint.lower, 1e-10);
      EXPECT_NEAR(parsed->limits->upper, joint.upper, 1e-10);
    }
    EXPECT_EQ(revolute, 41);
  }
}

TEST(UrdfExport, TotalMassAndInertiaSurviveTheRoundTrip) {
  const Body body = human_model::build_body(BodyParams{Sex::kFemale, 1.1, 0.95});
  const auto model = parse(body);
  ASSERT_TRUE(model);
  double mass = 0.0;
  for (int i = human_model::kBaseLink; i < human_model::kNumJoints; ++i) {
    const auto& link = body.link(i);
    const auto parsed = model->getLink(link.name);
    ASSERT_TRUE(parsed && parsed->inertial) << link.name;
    mass += parsed->inertial->mass;
    EXPECT_NEAR(parsed->inertial->izz, link.inertia(2, 2), 1e-12);
    EXPECT_NEAR(parsed->inertial->ixx, link.inertia(0, 0), 1e-12);
    EXPECT_NEAR(parsed->inertial->origin.position.z, link.com.z(), 1e-12);
  }
  EXPECT_NEAR(mass, 62.5, 1e-9);
}

TEST(UrdfExport, CapsulesBecomeACylinderAndTwoCapsAtItsEnds) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  const auto model = parse(body);
  ASSERT_TRUE(model);
  for (int link_index : {human_model::kBaseLink, human_model::link::kRightUpperArm,
                         human_model::link::kHips, human_model::link::kLeftFoot}) {
    const auto& link = body.link(link_index);
    const auto& shape = link.shapes.front();
    const auto& capsule = std::get<human_model::Capsule>(shape.geometry);
    const auto parsed = model->getLink(link.name);
    ASSERT_EQ(parsed->collision_array.size(), 3u) << link.name;
    ASSERT_EQ(parsed->visual_array.size(), 3u) << link.name;
    const auto& cylinder = *parsed->collision_array[0];
    EXPECT_EQ(cylinder.name, "capsule:" + shape.name);
    ASSERT_EQ(cylinder.geometry->type, urdf::Geometry::CYLINDER);
    const auto& c = static_cast<const urdf::Cylinder&>(*cylinder.geometry);
    EXPECT_NEAR(c.radius, capsule.radius, 1e-12);
    EXPECT_NEAR(c.length, capsule.length, 1e-12);
    EXPECT_TRUE(to_isometry(cylinder.origin).isApprox(shape.origin, 1e-10)) << link.name;
    std::set<double> cap_offsets;
    for (int k = 1; k <= 2; ++k) {
      const auto& cap = *parsed->collision_array[k];
      EXPECT_EQ(cap.name, "capsule_cap:" + shape.name);
      ASSERT_EQ(cap.geometry->type, urdf::Geometry::SPHERE);
      EXPECT_NEAR(static_cast<const urdf::Sphere&>(*cap.geometry).radius, capsule.radius, 1e-12);
      const Eigen::Vector3d local = shape.origin.inverse() * to_isometry(cap.origin).translation();
      EXPECT_NEAR(local.head<2>().norm(), 0.0, 1e-10);
      cap_offsets.insert(std::round(local.z() / capsule.length * 1e6) / 1e6);
    }
    EXPECT_EQ(cap_offsets, (std::set<double>{-0.5, 0.5}));
  }
}

TEST(UrdfExport, HeadIsTheUnitSphereMeshScaledToTheEllipsoid) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  human_model::UrdfOptions options;
  options.head_mesh_filename = "meshes/head.obj";
  options.robot_name = "patient";
  const auto model = urdf::parseURDF(human_model::to_urdf(body, options));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "patient");
  const auto head = model->getLink("head");
  // The ellipsoid, then the face and the nose capsules (a cylinder and two end spheres each).
  ASSERT_EQ(head->collision_array.size(), 7u);
  EXPECT_EQ(head->collision_array[0]->name, "ellipsoid:head");
  EXPECT_EQ(head->collision_array[1]->name, "capsule:face");
  EXPECT_EQ(head->collision_array[4]->name, "capsule:nose");
  ASSERT_EQ(head->collision_array[0]->geometry->type, urdf::Geometry::MESH);
  const auto& mesh = static_cast<const urdf::Mesh&>(*head->collision_array[0]->geometry);
  EXPECT_EQ(mesh.filename, "meshes/head.obj");
  const auto& ellipsoid =
      std::get<human_model::Ellipsoid>(body.link(human_model::link::kHead).shapes[0].geometry);
  EXPECT_TRUE(
      Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z).isApprox(ellipsoid.semi_axes));
}

TEST(UrdfExport, ElbowSphereIsVisualOnly) {
  const Body body = human_model::build_body(BodyParams{Sex::kMale, 1.0, 1.0});
  const auto model = parse(body);
  ASSERT_TRUE(model);
  const auto elbow = model->getLink(body.links[human_model::joint::kRightElbow].name);
  EXPECT_EQ(elbow->visual_array.size(), 1u);
  EXPECT_TRUE(elbow->collision_array.empty());
}

TEST(UnitSphereObj, IsAClosedOutwardMeshOnTheUnitSphere) {
  const int rings = 12, segments = 16;
  std::istringstream in(human_model::unit_sphere_obj(rings, segments));
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::string tag;
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    row >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      row >> v.x() >> v.y() >> v.z();
      vertices.push_back(v);
    } else if (tag == "f") {
      std::array<int, 3> f;
      row >> f[0] >> f[1] >> f[2];
      faces.push_back({f[0] - 1, f[1] - 1, f[2] - 1});
    }
  }
  EXPECT_EQ(vertices.size(), static_cast<size_t>(2 + (rings - 1) * segments));
  EXPECT_EQ(faces.size(), static_cast<size_t>(2 * segments * (rings - 1)));
  for (const auto& v : vertices) EXPECT_NEAR(v.norm(), 1.0, 1e-9);
  std::map<std::pair<int, int>, int> directed_edges;
  double signed_volume = 0.0;
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k) ++directed_edges[{f[k], f[(k + 1) % 3]}];
    signed_volume += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]])) / 6.0;
    const Eigen::Vector3d normal =
        (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
    EXPECT_GT(normal.dot(vertices[f[0]] + vertices[f[1]] + vertices[f[2]]), 0.0);
  }
  for (const auto& [edge, count] : directed_edges) {  // closed and consistently wound
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed_edges.count({edge.second, edge.first}), 1u);
  }
  EXPECT_GT(signed_volume, 0.9 * 4.0 / 3.0 * 3.14159265358979323846);
  EXPECT_LT(signed_volume, 4.0 / 3.0 * 3.14159265358979323846);
  EXPECT_THROW(human_model::unit_sphere_obj(1, 16), std::invalid_argument);
}
