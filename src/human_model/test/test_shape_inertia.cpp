#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "human_model/shape_inertia.hpp"

namespace {

using human_model::Geometry;

/// Midpoint-rule volume and inertia of the solid defined by `inside(x, y, z)` over the box
/// [-h, h]; plain scalar sums keep it fast in Debug builds too.
template <typename Inside>
std::pair<double, Eigen::Matrix3d> integrate(const Inside& inside, const Eigen::Vector3d& h, int n,
                                             double density) {
  const Eigen::Vector3d cell = 2.0 * h / n;
  const double dv = cell.prod();
  double volume = 0, xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -h.x() + (i + 0.5) * cell.x();
    for (int j = 0; j < n; ++j) {
      const double y = -h.y() + (j + 0.5) * cell.y();
      for (int k = 0; k < n; ++k) {
        const double z = -h.z() + (k + 0.5) * cell.z();
        if (!inside(x, y, z)) continue;
        volume += dv;
        xx += x * x, yy += y * y, zz += z * z, xy += x * y, xz += x * z, yz += y * z;
      }
    }
  }
  const double m = density * dv;
  Eigen::Matrix3d inertia;
  inertia << m * (yy + zz), -m * xy, -m * xz, -m * xy, m * (xx + zz), -m * yz, -m * xz, -m * yz,
      m * (xx + yy);
  return {volume, inertia};
}

template <typename Inside>
void expect_matches_integral(const Geometry& geometry, const Eigen::Vector3d& half_extent,
                             const Inside& inside) {
  const double mass = 3.0;
  const double v = human_model::volume(geometry);
  const auto [numeric_volume, numeric_inertia] = integrate(inside, half_extent, 120, mass / v);
  EXPECT_NEAR(numeric_volume, v, 0.01 * v);
  const Eigen::Matrix3d exact = human_model::solid_inertia(geometry, mass);
  EXPECT_LT((numeric_inertia - exact).norm(), 0.015 * exact.norm()) << exact << "\n"
                                                                    << numeric_inertia;
}

}  // namespace

TEST(ShapeInertia, CapsuleMatchesNumericalIntegration) {
  const human_model::Capsule c{0.05, 0.2};
  expect_matches_integral(c, Eigen::Vector3d(0.05, 0.05, 0.15), [&](double x, double y, double z) {
    const double dz = z - std::clamp(z, -c.length / 2, c.length / 2);
    return x * x + y * y + dz * dz <= c.radius * c.radius;
  });
}

TEST(ShapeInertia, SphereAndEllipsoidMatchNumericalIntegration) {
  expect_matches_integral(
      human_model::Sphere{0.04}, Eigen::Vector3d::Constant(0.04),
      [](double x, double y, double z) { return x * x + y * y + z * z <= 0.0016; });
  const Eigen::Vector3d axes(0.07, 0.1, 0.12);
  expect_matches_integral(human_model::Ellipsoid{axes}, axes, [&](double x, double y, double z) {
    const double a = x / axes.x(), b = y / axes.y(), c = z / axes.z();
    return a * a + b * b + c * c <= 1.0;
  });
}

TEST(ShapeInertia, BoundingBoxInertiaIsThatOfTheBoxAroundTheTurnedShape) {
  // A capsule r 0.05, cylinder 0.2, turned from z to x (human_creation.py's torso capsules):
  // Bullet's box is 0.3 x 0.1 x 0.1 m.
  human_model::Shape capsule{"c", human_model::Capsule{0.05, 0.2}, Eigen::Isometry3d::Identity()};
  capsule.origin.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  capsule.origin.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);  // the offset does not count
  const double m = 2.0;
  const Eigen::Matrix3d along_x = human_model::bounding_box_inertia(capsule, m);
  EXPECT_NEAR(along_x(0, 0), m / 12 * (0.01 + 0.01), 1e-12);
  EXPECT_NEAR(along_x(1, 1), m / 12 * (0.09 + 0.01), 1e-12);
  EXPECT_NEAR(along_x(2, 2), m / 12 * (0.09 + 0.01), 1e-12);
  EXPECT_TRUE(along_x.isDiagonal());
  // Turned 45 deg about z from there: the local box's corners reach 0.15 / sqrt2 + 0.05 / sqrt2
  // along x and y.
  capsule.origin.linear() =
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      capsule.origin.linear();
  const double h = (0.15 + 0.05) / std::sqrt(2.0);
  const Eigen::Matrix3d turned = human_model::bounding_box_inertia(capsule, m);
  EXPECT_NEAR(turned(0, 0), m / 12 * (4 * h * h + 0.01), 1e-12);
  EXPECT_NEAR(turned(2, 2), m / 12 * (8 * h * h), 1e-12);
  const human_model::Shape sphere{"s", human_model::Sphere{0.04}, Eigen::Isometry3d::Identity()};
  EXPECT_TRUE(human_model::bounding_box_inertia(sphere, 1.0)
                  .isApprox(Eigen::Matrix3d::Identity() * (2 * 0.08 * 0.08 / 12)));
}
