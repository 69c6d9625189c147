#include "jaco_model/parametric_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jaco_model {
namespace {

struct Ring {
  double axial;   // distance from the start point along the axis
  double radius;  // > 0
};

void check_axis(const char* shape, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                double radius, int segments) {
  const std::string name(shape);
  if (!(radius > 0.0))
    throw std::invalid_argument(name + ": radius must be > 0 (got " + std::to_string(radius) + ")");
  if ((to - from).norm() < 1e-12) throw std::invalid_argument(name + ": axis end points coincide");
  if (segments < 3)
    throw std::invalid_argument(name + ": segments must be >= 3 (got " + std::to_string(segments) +
                                ")");
}

// A closed solid of revolution around the axis from `from` to `to`: `rings` circles swept in
// order of increasing `axial`, closed by a fan to a point on the axis at each end.
Mesh revolve(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double start_pole,
             double end_pole, const std::vector<Ring>& rings, int segments) {
  const Eigen::Vector3d d = (to - from).normalized();
  const Eigen::Vector3d u = d.unitOrthogonal();
  const Eigen::Vector3d v = d.cross(u);
  const int ring_count = static_cast<int>(rings.size());
  Mesh mesh;
  mesh.vertices.resize(3, ring_count * segments + 2);
  for (int r = 0; r < ring_count; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double angle = 2.0 * M_PI * s / segments;
      mesh.vertices.col(r * segments + s) =
          from + rings[r].axial * d + rings[r].radius * (std::cos(angle) * u + std::sin(angle) * v);
    }
  }
  const int first_pole = ring_count * segments;
  const int last_pole = first_pole + 1;
  mesh.vertices.col(first_pole) = from + start_pole * d;
  mesh.vertices.col(last_pole) = from + end_pole * d;

  mesh.triangles.resize(3, 2 * segments * ring_count);
  int t = 0;
  auto at = [segments](int ring, int s) { return ring * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.col(t++) << first_pole, at(0, s + 1), at(0, s);
    for (int r = 0; r + 1 < ring_count; ++r) {
      mesh.triangles.col(t++) << at(r, s), at(r, s + 1), at(r + 1, s + 1);
      mesh.triangles.col(t++) << at(r, s), at(r + 1, s + 1), at(r + 1, s);
    }
    mesh.triangles.col(t++) << last_pole, at(ring_count - 1, s), at(ring_count - 1, s + 1);
  }
  mesh.parts.push_back({"solid", 0, t});
  return mesh;
}

}  // namespace

Mesh make_cylinder(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                   int segments) {
  check_axis("make_cylinder", from, to, radius, segments);
  const double length = (to - from).norm();
  return revolve(from, to, 0.0, length, {{0.0, radius}, {length, radius}}, segments);
}

Mesh make_capsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                  int segments, int rings) {
  check_axis("make_capsule", from, to, radius, segments);
  if (rings < 1)
    throw std::invalid_argument("make_capsule: rings must be >= 1 (got " + std::to_string(rings) +
                                ")");
  const double length = (to - from).norm();
  std::vector<Ring> circles;
  for (int k = 1; k <= rings; ++k) {
    const double latitude = -M_PI / 2 + k * (M_PI / 2) / rings;
    circles.push_back({radius * std::sin(latitude), radius * std::cos(latitude)});
  }
  for (int k = 0; k < rings; ++k) {
    const double latitude = k * (M_PI / 2) / rings;
    circles.push_back({length + radius * std::sin(latitude), radius * std::cos(latitude)});
  }
  return revolve(from, to, -radius, length + radius, circles, segments);
}

Mesh make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  if (!(size.array() > 0.0).all())
    throw std::invalid_argument("make_box: every edge length must be > 0");
  Mesh mesh;
  mesh.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    mesh.vertices.col(i) = center + corner.cwiseProduct(size);
  }
  // Corner i has bit 0 for +x, bit 1 for +y, bit 2 for +z; each face lists its corners
  // counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  mesh.triangles.resize(3, 12);
  for (int f = 0; f < 6; ++f) {
    mesh.triangles.col(2 * f) << faces[f][0], faces[f][1], faces[f][2];
    mesh.triangles.col(2 * f + 1) << faces[f][0], faces[f][2], faces[f][3];
  }
  mesh.parts.push_back({"solid", 0, 12});
  return mesh;
}

}  // namespace jaco_model
