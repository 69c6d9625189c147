#include "assistive_sim/cup.hpp"

#include <cmath>

#include "assistive_sim/props.hpp"

namespace assistive_sim::cup {
namespace {

constexpr double kFloorThickness = 0.01;  // m: a falling 5 mm sphere must not tunnel
constexpr double kWallThickness = 0.005;
constexpr double kBottomRadius = 0.03;  // inner, at the floor
constexpr double kTopRadius = 0.04;     // inner, at the rim
constexpr int kSegments = 16;

}  // namespace

Eigen::Isometry3d frame_in_tool() {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = Eigen::Vector3d(0, 0.06, 0);
  c.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return c;
}

Eigen::Vector3d top_centre_in_tool() {
  return frame_in_tool() * Eigen::Vector3d(0, 0, -0.055);
}

Eigen::Vector3d bottom_centre_in_tool() {
  return frame_in_tool() * Eigen::Vector3d(0, 0, 0.07);
}

LinkDescription link() {
  LinkDescription cup;
  cup.name = "cup";
  cup.mass = 1.0;  // drinking.py tool mass
  const Eigen::Vector3d bottom = bottom_centre_in_tool();
  const double height = (top_centre_in_tool() - bottom).norm();
  // Cup-local frame K: origin at the bottom centre, z along the cup axis (tool +y).
  Eigen::Isometry3d k = Eigen::Isometry3d::Identity();
  k.translation() = bottom;
  k.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
  floor.translation() = Eigen::Vector3d(0, 0, -0.5 * kFloorThickness);
  cup.collision.push_back(
      Shape::cylinder(kBottomRadius + kWallThickness, kFloorThickness, k * floor));
  // The walls: the 16-gon frustum inscribed in the inner radii, as leaning boxes (exact
  // sphere-box contacts for the water, and far cheaper than hulls through GJK).
  const double inscribed = std::cos(M_PI / kSegments);
  const double lean = std::atan((kTopRadius - kBottomRadius) * inscribed / height);
  props::add_polygon_walls(kSegments, kBottomRadius * inscribed, height, kWallThickness, lean,
                           M_PI / kSegments, k, cup.collision);
  // PyBullet's createMultiBody (tool.py passes no inertial frame) puts the centre of mass at the
  // mesh origin, the tool frame's, and takes the inertia of the collision shape's bounding box
  // (btCompoundShape::calculateLocalInertia): plastic_coffee_cup_vhacd.obj at scale 0.045 spans
  // 93.7 mm across (tool x and z) and 125.1 mm along the axis (tool y, from the mesh's bottom at
  // the origin up to the rim).
  cup.com_frame = Eigen::Isometry3d::Identity();
  cup.principal_inertia = props::box_inertia(cup.mass, Eigen::Vector3d(0.0937, 0.1251, 0.0937));
  return cup;
}

bool in_cylinder(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top, double radius,
                 const Eigen::Vector3d& point) {
  const Eigen::Vector3d axis = top - bottom;
  const double along = (point - bottom).dot(axis);
  if (along < 0 || along > axis.squaredNorm()) return false;
  return (point - bottom).cross(axis).norm() <= radius * axis.norm();
}

double roll_of(const Eigen::Matrix3d& r) {
  return std::atan2(r(2, 1), r(2, 2));
}

}  // namespace assistive_sim::cup
