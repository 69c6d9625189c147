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

/// The rim's centre in the tool frame, (0, 0.1255, 0): 1.05 cm beyond the top centre, as the mesh's
/// rim is beyond drinking.py's top centre.
Eigen::Vector3d rim_centre_in_tool();
/// m, the rim's outer lip from the cup's axis, where the water leaves a tilted cup.
double lip_radius();

/// The cup, 1 kg (drinking.py tool mass), in the tool frame, shaped as plastic_coffee_cup_vhacd.obj
/// at scale 0.045 (measured on its convex hulls): a 10 mm floor disc whose top is 7 mm above the
/// mesh's bottom (the tool origin), and two rings of 16 wall panels (boxes, 5 mm thick,
/// props::add_polygon_walls), 16-gon frusta inscribed in the inner radius: tapering from 33 mm at
/// the floor to 42 mm at 98 mm, then straight up to the rim at 125.5 mm.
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
