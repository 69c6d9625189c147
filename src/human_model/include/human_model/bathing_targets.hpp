#pragma once
// Bathing target points on a capsule, generated as Assistive Gym's util.capsule_points.
#include <Eigen/Core>
#include <vector>

namespace human_model {

/// Points on the cylinder surface of radius `radius` around the segment p1 -> p2: floor(|p2-p1| /
/// spacing) rings at (i+1)/(rings+1) of the way, floor(2 pi radius / spacing) points per ring at
/// angle steps spacing / radius, starting at the same in-plane vector as the reference. Throws
/// std::invalid_argument when p1 == p2 or radius or spacing is not > 0.
std::vector<Eigen::Vector3d> capsule_surface_points(const Eigen::Vector3d& p1,
                                                    const Eigen::Vector3d& p2, double radius,
                                                    double spacing);

}  // namespace human_model
