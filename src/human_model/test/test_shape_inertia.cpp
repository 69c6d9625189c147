#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "human_model/shape_inertia.hpp"

namespace {

using human_model::Geometry;

/// Midpoint-rule volume and inertia of the solid defined by `inside` over [-h, h]^3.
template <typename Inside>
std::pair<double, Eigen::Matrix3d> integrate(const Inside& inside, const Eigen::Vector3d& h, int n,
                                             double density) {
  const Eigen::Vector3d cell = 2.0 * h / n;
  const double dv = cell.prod();
  double volume = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p =
            -h + (Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Constant(0.5)).cwiseProduct(cell);
        if (!inside(p)) continue;
        volume += dv;
        inertia +=
            density * dv * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
      }
    }
  }
  return {volume, inertia};
}

void expect_matches_integral(const Geometry& geometry, const Eigen::Vector3d& half_extent,
                             const std::function<bool(const Eigen::Vector3d&)>& inside) {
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
  expect_matches_integral(c, Eigen::Vector3d(0.05, 0.05, 0.15), [&](const Eigen::Vector3d& p) {
    const double z = std::clamp(p.z(), -c.length / 2, c.length / 2);
    return (p - Eigen::Vector3d(0, 0, z)).norm() <= c.radius;
  });
}

TEST(ShapeInertia, SphereAndEllipsoidMatchNumericalIntegration) {
  expect_matches_integral(human_model::Sphere{0.04}, Eigen::Vector3d::Constant(0.04),
                          [](const Eigen::Vector3d& p) { return p.norm() <= 0.04; });
  const Eigen::Vector3d axes(0.07, 0.1, 0.12);
  expect_matches_integral(human_model::Ellipsoid{axes}, axes, [&](const Eigen::Vector3d& p) {
    return p.cwiseQuotient(axes).squaredNorm() <= 1.0;
  });
}
