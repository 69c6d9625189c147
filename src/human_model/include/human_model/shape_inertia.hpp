#pragma once
// Volume and solid-body inertia of the body's primitive shapes, uniform density.
#include <Eigen/Core>

#include "human_model/body.hpp"

namespace human_model {

double volume(const Geometry& geometry);

/// Inertia tensor of a solid `geometry` of `mass` about its centre, in the shape frame's axes.
Eigen::Matrix3d solid_inertia(const Geometry& geometry, double mass);

/// The inertia PyBullet gives a link of `mass` whose collision shape is `shape`, in link-frame
/// axes: that of the solid box bounding the shape (btCompoundShape::calculateLocalInertia), where
/// Bullet bounds the shape by its local box (capsule: radius, radius, radius + length / 2; sphere;
/// ellipsoid: its semi-axes) turned into the link frame. Bullet applies it about the link's
/// centre of mass, wherever the box lies.
Eigen::Matrix3d bounding_box_inertia(const Shape& shape, double mass);

}  // namespace human_model
