#include "assistive_sim/props.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace assistive_sim::props {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = r;
  return t;
}

/// One wall panel `side` wide and `height` high (measured vertically), `thickness` thick, leaning
/// outward by `lean` rad, turned by `azimuth` about z; the middle of its inner face lies
/// `inner_distance` out from the z axis of `frame`, at half the height.
void add_leaning_panel(double inner_distance, double side, double height, double thickness,
                       double lean, double azimuth, const Eigen::Isometry3d& frame,
                       std::vector<Shape>& shapes) {
  const Eigen::Matrix3d around =
      Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(lean, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Middle of the panel's inner face, then half a thickness along its outward normal.
  const Eigen::Vector3d inner_middle(inner_distance, 0, 0.5 * height);
  const Eigen::Vector3d centre = inner_middle + 0.5 * thickness * (tilt * Eigen::Vector3d::UnitX());
  shapes.push_back(Shape::box(Eigen::Vector3d(thickness, side, height / std::cos(lean)),
                              frame * at(around * centre, around * tilt)));
}

/// Four wall panels around a rectangle of inner half-sizes `half` (x, y) at the floor (z = 0 of
/// `frame`), leaning outward by `lean` rad from the vertical, `height` high. Each panel runs past
/// the corners to its neighbours' outer faces, so the corners are closed.
void add_rectangular_walls(const Eigen::Vector2d& half, double height, double thickness,
                           double lean, const Eigen::Isometry3d& frame,
                           std::vector<Shape>& shapes) {
  const double overhang = height * std::tan(lean);
  for (int k = 0; k < 4; ++k) {  // outward normals +x, +y, -x, -y
    const int axis = k % 2;
    add_leaning_panel(half[axis] + 0.5 * overhang, 2.0 * (half[1 - axis] + overhang + thickness),
                      height, thickness, lean, k * M_PI / 2.0, frame, shapes);
  }
}

LinkDescription static_link(const std::string& name) {
  LinkDescription link;
  link.name = name;
  return link;
}

}  // namespace

Eigen::Vector3d box_inertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

void add_polygon_walls(int sides, double apothem, double height, double thickness, double lean,
                       double first_azimuth, const Eigen::Isometry3d& frame,
                       std::vector<Shape>& shapes) {
  const double top_apothem = apothem + height * std::tan(lean);
  const double side = 2.0 * (top_apothem + thickness) * std::tan(M_PI / sides);
  for (int k = 0; k < sides; ++k) {
    add_leaning_panel(0.5 * (apothem + top_apothem), side, height, thickness, lean,
                      first_azimuth + k * (2.0 * M_PI / sides), frame, shapes);
  }
}

BodyDescription single_link_body(const std::string& name, LinkDescription link) {
  BodyDescription body;
  body.name = name;
  body.links.push_back(std::move(link));
  return body;
}

BodyDescription wheelchair() {
  LinkDescription link = static_link("wheelchair");
  auto& s = link.collision;
  s.push_back(Shape::box(Eigen::Vector3d(0.5, 0.45, 0.07), at(0, 0.025, 0.445)));   // seat
  s.push_back(Shape::box(Eigen::Vector3d(0.5, 0.06, 0.6), at(0, 0.22, 0.78)));      // backrest
  s.push_back(Shape::box(Eigen::Vector3d(0.05, 0.4, 0.04), at(-0.27, 0.0, 0.68)));  // armrests
  s.push_back(Shape::box(Eigen::Vector3d(0.05, 0.4, 0.04), at(0.27, 0.0, 0.68)));
  s.push_back(Shape::box(Eigen::Vector3d(0.5, 0.6, 0.12), at(0, 0.0, 0.3)));  // frame, battery
  const Eigen::Matrix3d axis_x =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (double x : {-0.28, 0.28}) {
    for (double y : {-0.2, 0.2}) {
      s.push_back(Shape::cylinder(0.17, 0.04, at(Eigen::Vector3d(x, y, 0.17), axis_x)));
    }
  }
  s.push_back(Shape::box(Eigen::Vector3d(0.4, 0.15, 0.03), at(0, -0.45, 0.1)));  // footrest
  return single_link_body("wheelchair", std::move(link));
}

BodyDescription table() {
  LinkDescription link = static_link("table");
  link.collision.push_back(Shape::box(Eigen::Vector3d(1.5, 1.0, 0.05), at(0, 0, 0.7)));
  return single_link_body("table", std::move(link));
}

BodyDescription bowl() {
  LinkDescription link = static_link("bowl");
  link.mass = 0.1;  // dinnerware/bowl.urdf
  link.com_frame = at(0, 0, 0.01);
  link.principal_inertia = box_inertia(link.mass, Eigen::Vector3d(0.12, 0.12, 0.04));
  link.collision.push_back(Shape::cylinder(0.05, 0.01, at(0, 0, 0.005)));
  add_polygon_walls(8, 0.05, 0.04, 0.004, 0.3, 0.0, at(0, 0, 0), link.collision);
  return single_link_body("bowl", std::move(link));
}

BodyDescription ground() {
  LinkDescription link = static_link("ground");
  link.collision.push_back(Shape::box(Eigen::Vector3d(30, 30, 10), at(0, 0, -5)));
  return single_link_body("ground", std::move(link));
}

Eigen::Isometry3d spoon_bowl_frame() {
  // World-aligned at the Feeding start pose: its z (up) is the spoon frame's y rotated by the
  // mount's -0.1 rad roll, its y (toward the person) the spoon frame's -z.
  return at(Eigen::Vector3d::Zero(),
            Eigen::AngleAxisd(-M_PI / 2 + 0.1, Eigen::Vector3d::UnitX()).toRotationMatrix()) *
         at(0, 0.005, 0);
}

LinkDescription spoon() {
  LinkDescription link;
  link.name = "spoon";
  link.mass = 1.0;  // Assistive Gym feeding.py tool mass
  const Eigen::Isometry3d bowl_centre = spoon_bowl_frame();
  // Assistive Gym's spoon (spoon_vhacd.obj at scale 0.08) has a bowl about 33 mm wide, 59 mm long
  // and 11-12 mm deep: a rectangular floor and four walls leaning out 30 deg approximate it
  // (36 x 54 mm at the rim). The floor plate is thick so that falling food cannot tunnel.
  const Eigen::Vector2d half_floor(0.011, 0.020);
  const double wall = 0.006, height = 0.012, floor = 0.015;
  link.collision.push_back(
      Shape::box(Eigen::Vector3d(2 * (half_floor.x() + wall), 2 * (half_floor.y() + wall), floor),
                 bowl_centre * at(0, 0, -0.5 * floor)));
  add_rectangular_walls(half_floor, height, wall, M_PI / 6, bowl_centre, link.collision);
  // Handle: from the back wall toward the gripper (world -y at the start pose).
  link.collision.push_back(
      Shape::box(Eigen::Vector3d(0.012, 0.08, 0.004), bowl_centre * at(0, -0.068, 0.004)));
  // PyBullet's createMultiBody (tool.py passes no inertial frame) puts the centre of mass at the
  // mesh origin, the spoon frame's, and takes the inertia of the collision shape's bounding box
  // (btCompoundShape::calculateLocalInertia): spoon_vhacd.obj at scale 0.08 spans 35.9 mm (x),
  // 16.7 mm (y, out of the bowl) and 169.2 mm (z, from the tip 30 mm ahead of the origin back
  // along the handle).
  link.com_frame = Eigen::Isometry3d::Identity();
  link.principal_inertia = box_inertia(link.mass, Eigen::Vector3d(0.0359, 0.0167, 0.1692));
  return link;
}

namespace {
const Eigen::Vector3d kWiperHandle(0.04, 0.04, 0.06), kWiperPlate(0.10, 0.05, 0.01),
    kWiperCloth(0.09, 0.04, 0.005);     // wiper.urdf box sizes, m
constexpr double kWiperLinkMass = 0.1;  // kg, each of the three links
}  // namespace

Eigen::Isometry3d wiper_cloth_frame() {
  return at(0, 0, -0.039);
}

LinkDescription wiper(std::optional<double> urdf_link_inertia) {
  if (urdf_link_inertia && !(*urdf_link_inertia > 0)) {
    throw std::invalid_argument("props::wiper: urdf_link_inertia must be > 0 (got " +
                                std::to_string(*urdf_link_inertia) + ")");
  }
  LinkDescription link;
  link.name = "wiper";
  link.mass = 3 * kWiperLinkMass;
  link.collision.push_back(Shape::box(kWiperHandle, at(0, 0, -0.01)));
  link.collision.push_back(Shape::box(kWiperPlate, at(0, 0, -0.035)));
  link.collision.push_back(Shape::box(kWiperCloth, wiper_cloth_frame()));
  // Each link's inertia about its own centre plus its offset from the common centre of mass.
  const double centre_z = (-0.01 - 0.035 - 0.039) / 3.0;
  link.com_frame = at(0, 0, centre_z);
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
  const std::pair<Eigen::Vector3d, double> links[] = {
      {kWiperHandle, -0.01}, {kWiperPlate, -0.035}, {kWiperCloth, -0.039}};
  for (const auto& [size, z] : links) {
    const double d2 = (z - centre_z) * (z - centre_z);
    const Eigen::Vector3d own = urdf_link_inertia ? Eigen::Vector3d::Constant(*urdf_link_inertia)
                                                  : box_inertia(kWiperLinkMass, size);
    inertia += own + kWiperLinkMass * Eigen::Vector3d(d2, d2, 0);
  }
  link.principal_inertia = inertia;
  return link;
}

LinkDescription wiper_cloth() {
  LinkDescription link;
  link.name = "wiper_cloth";
  link.collision.push_back(Shape::box(kWiperCloth, Eigen::Isometry3d::Identity()));
  return link;
}

LinkDescription particle(double radius, double mass) {
  LinkDescription link;
  link.name = "particle";
  link.mass = mass;
  const double i = 0.4 * mass * radius * radius;  // solid sphere
  link.principal_inertia = Eigen::Vector3d::Constant(i);
  link.collision.push_back(Shape::sphere(radius, Eigen::Isometry3d::Identity()));
  return link;
}

}  // namespace assistive_sim::props
