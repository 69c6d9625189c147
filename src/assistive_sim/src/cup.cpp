#include "assistive_sim/cup.hpp"

#include <cmath>

#include "assistive_sim/props.hpp"

namespace assistive_sim::cup {
namespace {

// plastic_coffee_cup_vhacd.obj at scale 0.045, measured on its 41 convex hulls (tool frame, the
// cup's axis along +y from the mesh's bottom at the origin): a 7 mm floor, a wall tapering from
// 33 mm inner radius at the floor to 42 mm at 98 mm, then a straight band of 42 mm up to the rim
// at 125.5 mm (the outer lip 47 mm from the axis).
constexpr double kFloorTop = 0.007;     // tool y
constexpr double kTaperTop = 0.098;     // tool y, where the band begins
constexpr double kRim = 0.1255;         // tool y
constexpr double kFloorRadius = 0.033;  // inner, at the floor
constexpr double kBandRadius = 0.042;   // inner, from kTaperTop to the rim
// m, thicker than the mesh's 7 mm floor (it reaches 3 mm below the mesh's bottom): a falling 5 mm
// sphere must not tunnel through it.
constexpr double kFloorThickness = 0.01;
constexpr double kWallThickness = 0.005;
constexpr int kSegments = 16;

// Cup-local frame at tool height y: z along the cup's axis (tool +y).
Eigen::Isometry3d along_axis(double y) {
  Eigen::Isometry3d k = Eigen::Isometry3d::Identity();
  k.translation() = Eigen::Vector3d(0, y, 0);
  k.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return k;
}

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

Eigen::Vector3d rim_centre_in_tool() {
  return Eigen::Vector3d(0, kRim, 0);
}

double lip_radius() {
  return kBandRadius + kWallThickness;
}

LinkDescription link() {
  LinkDescription cup;
  cup.name = "cup";
  cup.mass = 1.0;  // drinking.py tool mass
  Eigen::Isometry3d floor = along_axis(kFloorTop);
  floor.translation().y() -= 0.5 * kFloorThickness;
  cup.collision.push_back(Shape::cylinder(kFloorRadius + kWallThickness, kFloorThickness, floor));
  // The walls: 16-gon frusta inscribed in the inner radii, as leaning boxes (exact sphere-box
  // contacts for the water, and far cheaper than hulls through GJK): the taper, then the band.
  const double inscribed = std::cos(M_PI / kSegments);
  const double taper_height = kTaperTop - kFloorTop;
  const double lean = std::atan((kBandRadius - kFloorRadius) * inscribed / taper_height);
  props::add_polygon_walls(kSegments, kFloorRadius * inscribed, taper_height, kWallThickness, lean,
                           M_PI / kSegments, along_axis(kFloorTop), cup.collision);
  props::add_polygon_walls(kSegments, kBandRadius * inscribed, kRim - kTaperTop, kWallThickness,
                           0.0, M_PI / kSegments, along_axis(kTaperTop), cup.collision);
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
