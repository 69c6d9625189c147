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
