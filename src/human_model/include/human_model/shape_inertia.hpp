#pragma once
// Volume and solid-body inertia of the body's primitive shapes, uniform density.
#include <Eigen/Core>

#include "human_model/body.hpp"

namespace human_model {

double volume(const Geometry& geometry);

/// Inertia tensor of a solid `geometry` of `mass` about its centre, in the shape frame's axes.
Eigen::Matrix3d solid_inertia(const Geometry& geometry, double mass);

}  // namespace human_model
