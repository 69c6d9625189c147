#include "human_model/shape_inertia.hpp"

#include <cmath>

#include "angles.hpp"

namespace human_model {
namespace {

struct VolumeOf {
  double operator()(const Capsule& c) const {
    return kPi * c.radius * c.radius * c.length + 4.0 / 3.0 * kPi * std::pow(c.radius, 3);
  }
  double operator()(const Sphere& s) const { return 4.0 / 3.0 * kPi * std::pow(s.radius, 3); }
  double operator()(const Ellipsoid& e) const { return 4.0 / 3.0 * kPi * e.semi_axes.prod(); }
};

struct InertiaOf {
  double mass;
  Eigen::Matrix3d operator()(const Capsule& c) const {
    // Cylinder plus two half-spheres; each half-sphere's centroid lies 3r/8 beyond the cylinder
    // end and its transverse inertia about that centroid is 83/320 m r^2.
    const double r = c.radius, l = c.length;
    const double cylinder_volume = kPi * r * r * l;
    const double total_volume = VolumeOf{}(c);
    const double m_cylinder = mass * cylinder_volume / total_volume;
    const double m_spheres = mass - m_cylinder;
    const double axial = m_cylinder * r * r / 2.0 + m_spheres * 2.0 * r * r / 5.0;
    const double transverse = m_cylinder * (l * l / 12.0 + r * r / 4.0) +
                              m_spheres * (2.0 * r * r / 5.0 + l * l / 4.0 + 3.0 * r * l / 8.0);
    return Eigen::Vector3d(transverse, transverse, axial).asDiagonal();
  }
  Eigen::Matrix3d operator()(const Sphere& s) const {
    return Eigen::Matrix3d::Identity() * (2.0 / 5.0 * mass * s.radius * s.radius);
  }
  Eigen::Matrix3d operator()(const Ellipsoid& e) const {
    const Eigen::Vector3d sq = e.semi_axes.cwiseAbs2();
    return (mass / 5.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y()))
        .asDiagonal();
  }
};

struct LocalHalfExtents {
  Eigen::Vector3d operator()(const Capsule& c) const {
    return Eigen::Vector3d(c.radius, c.radius, c.radius + c.length / 2.0);
  }
  Eigen::Vector3d operator()(const Sphere& s) const { return Eigen::Vector3d::Constant(s.radius); }
  Eigen::Vector3d operator()(const Ellipsoid& e) const { return e.semi_axes; }
};

}  // namespace

double volume(const Geometry& geometry) {
  return std::visit(VolumeOf{}, geometry);
}

Eigen::Matrix3d solid_inertia(const Geometry& geometry, double mass) {
  return std::visit(InertiaOf{mass}, geometry);
}

Eigen::Matrix3d bounding_box_inertia(const Shape& shape, double mass) {
  const Eigen::Vector3d half =
      shape.origin.linear().cwiseAbs() * std::visit(LocalHalfExtents{}, shape.geometry);
  const Eigen::Vector3d l2 = (2.0 * half).cwiseAbs2();
  return (mass / 12.0 * Eigen::Vector3d(l2.y() + l2.z(), l2.x() + l2.z(), l2.x() + l2.y()))
      .asDiagonal();
}

}  // namespace human_model
