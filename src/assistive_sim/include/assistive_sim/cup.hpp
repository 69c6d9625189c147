#pragma once
// The Drinking cup (assistive_gym.md §2.2): an open container built from primitives, and the cup
// frame of drinking.py with its top and bottom centres, which the reward and the "in the cup"
// predicate use.
#include <Eigen/Geometry>

#include "assistive_sim/body_description.hpp"

namespace assistive_sim::cup {

/// drinking.py: C = tool base pose * (translate (0, 0.06, 0), rotate Euler (pi/2, 0, 0)).
Eigen::Isometry3d frame_in_tool();
/// Top and bottom centres in the tool frame: C * (0, 0, -0.055) and C * (0, 0, 0.07), i.e.
/// (0, 0.115, 0) and (0, -0.01, 0): the cup's axis is the tool frame's +y.
Eigen::Vector3d top_centre_in_tool();
Eigen::Vector3d bottom_centre_in_tool();
constexpr double kPredicateRadius = 0.05;  // m, util.points_in_cylinder radius of drinking.py

/// The cup, 1 kg (drinking.py tool mass), in the tool frame: a 10 mm floor disc whose top is the
/// bottom centre, and 16 wall panels (boxes, 5 mm thick, props::add_polygon_walls) from the floor
/// to the top centre's height: a 16-gon frustum inscribed in an inner radius growing from 0.03 m
/// at the floor to 0.04 m at the rim (the plastic coffee cup at scale 0.045 is about 8 cm across
/// and 12.5 cm high).
LinkDescription link();

/// True when `point` lies in the cylinder of `radius` between `bottom` and `top`
/// (util.points_in_cylinder): its projection on the axis falls between the two centres and it is
/// at most `radius` from the axis.
bool in_cylinder(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top, double radius,
                 const Eigen::Vector3d& point);

/// Roll of `rotation` as PyBullet's getEulerFromQuaternion returns it (the x angle of
/// R = Rz(yaw) Ry(pitch) Rx(roll)), in (-pi, pi].
double roll_of(const Eigen::Matrix3d& rotation);

}  // namespace assistive_sim::cup
