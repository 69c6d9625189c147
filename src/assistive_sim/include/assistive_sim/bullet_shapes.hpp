#pragma once
// Bullet collision shapes of every link of a body, built once per env from the shared
// description and reused by every episode (shapes are immutable once built).
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "assistive_sim/body_description.hpp"

namespace assistive_sim {

class BulletShapes {
 public:
  /// Shapes of each link in its centre-of-mass frame (`in_com_frame`, for multibodies and rigid
  /// bodies) or in its URDF frame (static colliders). `margin` in m (PyBullet uses 0.001).
  /// `sphere_padding` (m) pads the bounding box of a link that is a lone sphere, so that contacts
  /// with compound shapes start that far before touching (fast small particles).
  BulletShapes(const BodyDescription& body, bool in_com_frame, double margin = 0.001,
               double sphere_padding = 0.0);
  /// The compound of `link`'s collision shapes, or nullptr when it has none.
  btCollisionShape* link(int link) const { return link_shapes_.at(link); }

 private:
  std::vector<std::unique_ptr<btCollisionShape>> owned_;
  std::vector<btCollisionShape*> link_shapes_;  // (links)
};

}  // namespace assistive_sim
