#pragma once
// FCL geometry of a body: the shapes (shared, immutable, built once from the description) and a
// posed instance per env whose collision objects follow the link poses.
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "assistive_sim/body_description.hpp"

namespace assistive_sim {

/// The FCL shapes of every link; immutable after construction, shared between envs.
class FclShapes {
 public:
  explicit FclShapes(const BodyDescription& body);

  struct Entry {
    int link = 0;
    Eigen::Isometry3d origin;  // shape frame in the link frame
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t link_count() const { return link_count_; }

 private:
  std::vector<Entry> entries_;
  std::size_t link_count_ = 0;
};

/// Collision objects of one body in one env, posed by set_link_poses().
class FclBody {
 public:
  explicit FclBody(std::shared_ptr<const FclShapes> shapes);

  /// Moves every shape to its link's world pose (`poses` has one entry per link).
  void set_link_poses(const std::vector<Eigen::Isometry3d>& poses);

  struct Object {
    int link;
    fcl::CollisionObjectd object;
  };
  const std::vector<Object>& objects() const { return objects_; }
  /// Links excluded from every query (e.g. the robot's base inside its mount).
  void set_link_enabled(int link, bool enabled);
  bool link_enabled(int link) const { return enabled_.at(link); }

 private:
  std::shared_ptr<const FclShapes> shapes_;
  std::vector<Object> objects_;
  std::vector<bool> enabled_;  // (links)
};

}  // namespace assistive_sim
