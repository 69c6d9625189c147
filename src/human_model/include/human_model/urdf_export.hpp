#pragma once
// The body as URDF text, loadable by urdfdom and any URDF viewer.
//
// URDF has no capsule or ellipsoid, so shapes are written in standard elements with a naming rule
// that a loader may use to rebuild the exact primitive (or ignore, getting the same solid):
//   capsule  -> <cylinder> named "capsule:<shape>" plus two <sphere> caps named
//               "capsule_cap:<shape>" at the cylinder ends;
//   ellipsoid (the head) -> <mesh filename=head_mesh_filename scale="a b c"> named
//               "ellipsoid:<shape>": the mesh is a unit sphere (unit_sphere_obj()), so the scale
//               is the semi-axes;
//   sphere   -> <sphere> named "<shape>".
// Each collision element has a matching visual element; the elbow sphere is visual only.
// Joint limits are the nominal ones (limit_scale 1); the `limits` impairment is applied by the
// simulator through scaled_limits(). Effort and velocity limits are written as 1 (the human motor
// force of human.py); the simulator sets its own per task.
#include <string>

#include "human_model/body.hpp"

namespace human_model {

struct UrdfOptions {
  std::string robot_name;                             // empty: "human_male" or "human_female"
  std::string head_mesh_filename = "human_head.obj";  // as written in <mesh filename="...">
};

std::string to_urdf(const Body& body, const UrdfOptions& options = {});

/// A closed, outward-wound triangle mesh of the unit sphere in Wavefront OBJ text: `rings` >= 2
/// latitude bands and `segments` >= 3 longitudes. Throws std::invalid_argument otherwise.
std::string unit_sphere_obj(int rings = 12, int segments = 16);

}  // namespace human_model
