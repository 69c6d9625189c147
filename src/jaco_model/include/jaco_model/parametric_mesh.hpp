#pragma once
// Closed triangle meshes of simple solids, sized in metres, for link and prop geometry.

#include <Eigen/Core>

#include "jaco_model/mesh.hpp"

namespace jaco_model {

/// A cylinder with flat caps whose axis runs from `from` to `to`; `segments` facets around it.
/// Throws std::invalid_argument if the radius is not positive, the ends coincide or segments < 3.
Mesh make_cylinder(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                   int segments = 32);

/// A capsule: a tube from `from` to `to` closed by hemispheres of the same radius, so it reaches
/// `radius` beyond both end points. `rings` latitude bands per hemisphere.
/// Throws std::invalid_argument if the radius is not positive, the ends coincide, segments < 3 or
/// rings < 1.
Mesh make_capsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                  int segments = 32, int rings = 8);

/// An axis-aligned box centred at `center` with edge lengths `size`.
/// Throws std::invalid_argument if an edge length is not positive.
Mesh make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size);

}  // namespace jaco_model
