#pragma once
// Furniture, dishes and tools as simple documented geometry (boxes, cylinders, spheres), built in
// code as single-link BodyDescriptions. Sizes follow the reference scene (assistive_gym.md §2.1)
// where it gives them (table top, food); the rest are ordinary dimensions of the objects.
#include <optional>

#include "assistive_sim/body_description.hpp"

namespace assistive_sim::props {

/// Principal inertia of a solid box of `mass` and full extents `size`: also what PyBullet gives
/// a mesh tool, the box bounding its collision shape (btCompoundShape::calculateLocalInertia).
Eigen::Vector3d box_inertia(double mass, const Eigen::Vector3d& size);

/// Powered wheelchair in world coordinates (origin on the floor below the seat centre; the person
/// faces -y): seat top at z 0.48, backrest behind (+y), armrests at x = +-0.27, wheels r 0.17
/// inside |x| <= 0.3 so the robot mount at x = -0.35 stays clear, footrest at y = -0.45.
BodyDescription wheelchair();

/// Table of table_tall.urdf: a static top 1.5 x 1 x 0.05 m centred at z = 0.7 (origin on the
/// floor).
BodyDescription table();

/// `sides` wall panels (boxes, so a particle meets them through Bullet's exact sphere-box contact)
/// around a regular polygon of inner apothem `apothem` at the floor (z = 0 of `frame`), leaning
/// outward by `lean` rad from the vertical, `height` high, `thickness` thick; panel k faces
/// azimuth first_azimuth + k 2 pi / sides and runs on to its neighbours' outer faces.
void add_polygon_walls(int sides, double apothem, double height, double thickness, double lean,
                       double first_azimuth, const Eigen::Isometry3d& frame,
                       std::vector<Shape>& shapes);

/// Soup bowl: floor disk r 0.05 m and eight wall panels (height 0.04 m, leaning out 0.3 rad),
/// 0.1 kg, origin at the bottom centre.
BodyDescription bowl();

/// The floor: a 30 x 30 x 10 m box with its top at z = 0 (plane.urdf's collision box).
BodyDescription ground();

/// The spoon, 1 kg: a shallow bowl shaped as Assistive Gym's spoon mesh (a rectangular floor
/// 22 x 40 mm, walls 12 mm high, 6 mm thick, leaning out 30 deg: 36 x 54 mm at the rim) on a
/// 15 mm floor plate (thick so falling food cannot tunnel), and a
/// handle toward the gripper. Frame = the tool base frame welded to the
/// end effector; with the Feeding mount (tool offset RPY (-0.1, -pi/2, 0) on EE RPY
/// (pi/2, 0, pi/2)) the bowl opens straight up in the world and its floor top is at the frame
/// origin, centred at world (0, 0.005, 0) from it, under the spawn points of the food.
LinkDescription spoon();

/// The spoon's bowl frame in the spoon frame: origin at the centre of the bowl floor, z out of
/// the bowl (world up at the Feeding start pose), y toward the tip (toward the person).
Eigen::Isometry3d spoon_bowl_frame();

/// The bed-bathing wiper (bed_bathing/wiper.urdf), 0.3 kg (3 x 0.1 kg), in the tool base frame
/// (the handle's): the handle box 0.04 x 0.04 x 0.06 m at z -0.01, the tool plate 0.10 x 0.05 x
/// 0.01 m at z -0.035 and the cloth 0.09 x 0.04 x 0.005 m at z -0.039 (wiper_cloth_frame()),
/// 1.5 mm proud of the plate. One rigid link whose inertia is the three links' about the common
/// centre of mass. Each link's own is its box's, as PyBullet's loadURDF computes it: without
/// URDF_USE_INERTIA_FROM_FILE, which tool.py does not pass, it ignores the URDF's inertia and
/// takes that of the link's collision shapes (URDF2Bullet, btCompoundShape::calculateLocalInertia).
/// With `urdf_link_inertia` (kg m^2) each link has that about each axis of its own centre
/// instead (wiper.urdf: 1, which makes the wrist motors, force 1, slow to turn it).
LinkDescription wiper(std::optional<double> urdf_link_inertia = std::nullopt);

/// Index of the cloth box among wiper()'s collision shapes (handle, plate, cloth): the child of
/// the wiper's Bullet compound that wipes.
constexpr int kWiperClothShape = 2;

/// The cloth's frame (wiper.urdf link 1) in the wiper's tool frame: its centre, axes unrotated.
Eigen::Isometry3d wiper_cloth_frame();

/// The cloth box alone in its own frame (the FCL body of the wiping predicate).
LinkDescription wiper_cloth();

/// A food or water particle: a sphere of `radius` and `mass` (Assistive Gym: 0.005 m, 1 g).
LinkDescription particle(double radius, double mass);

/// A body made of one link.
BodyDescription single_link_body(const std::string& name, LinkDescription link);

}  // namespace assistive_sim::props
