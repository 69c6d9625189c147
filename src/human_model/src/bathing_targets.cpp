#include "human_model/bathing_targets.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "angles.hpp"

namespace human_model {

std::vector<Eigen::Vector3d> capsule_surface_points(const Eigen::Vector3d& p1,
                                                    const Eigen::Vector3d& p2, double radius,
                                                    double spacing) {
  const double length = (p2 - p1).norm();
  if (!(length > 0.0) || !(radius > 0.0) || !(spacing > 0.0)) {
    std::ostringstream message;
    message << "capsule_surface_points: expected |p2 - p1|, radius and spacing > 0 (got " << length
            << ", " << radius << ", " << spacing << ")";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Vector3d axis = (p2 - p1) / length;
  // The reference's orthogonal_vector: cross the axis with the unit vector after its largest entry.
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  const Eigen::Vector3d ortho = axis.cross(Eigen::Vector3d::Unit((largest + 1) % 3)).normalized();
  const Eigen::Vector3d normal = axis.cross(ortho);

  const int rings = static_cast<int>(length / spacing);
  const int points_per_ring = static_cast<int>(2.0 * kPi * radius / spacing);
  const double angle_step = spacing / radius;
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(rings) * static_cast<size_t>(points_per_ring));
  for (int i = 0; i < rings; ++i) {
    const Eigen::Vector3d centre = p1 + (p2 - p1) * (static_cast<double>(i + 1) / (rings + 1));
    for (int j = 0; j < points_per_ring; ++j) {
      const double theta = angle_step * j;
      points.push_back(centre + radius * std::cos(theta) * ortho +
                       radius * std::sin(theta) * normal);
    }
  }
  return points;
}

}  // namespace human_model
