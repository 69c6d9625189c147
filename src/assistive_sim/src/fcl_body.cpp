#include "assistive_sim/fcl_body.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <stdexcept>

namespace assistive_sim {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& shape) {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  switch (shape.type) {
    case ShapeType::kSphere:
      geometry = std::make_shared<fcl::Sphered>(shape.radius);
      break;
    case ShapeType::kBox:
      geometry = std::make_shared<fcl::Boxd>(shape.box_size);
      break;
    case ShapeType::kCylinder:
      geometry = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
      break;
    case ShapeType::kCapsule:
      geometry = std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
      break;
    case ShapeType::kConvexHull:
      geometry = std::make_shared<fcl::Convexd>(
          std::make_shared<const std::vector<Eigen::Vector3d>>(shape.hull->vertices),
          shape.hull->num_faces, std::make_shared<const std::vector<int>>(shape.hull->faces));
      break;
  }
  geometry->computeLocalAABB();
  return geometry;
}

}  // namespace

FclShapes::FclShapes(const BodyDescription& body) : link_count_(body.links.size()) {
  for (std::size_t l = 0; l < body.links.size(); ++l) {
    for (const Shape& shape : body.links[l].collision) {
      entries_.push_back(Entry{static_cast<int>(l), shape.origin, make_geometry(shape)});
    }
  }
}

FclBody::FclBody(std::shared_ptr<const FclShapes> shapes)
    : shapes_(std::move(shapes)), enabled_(shapes_->link_count(), true) {
  objects_.reserve(shapes_->entries().size());
  for (const auto& entry : shapes_->entries()) {
    objects_.push_back(Object{entry.link, fcl::CollisionObjectd(entry.geometry)});
  }
}

void FclBody::set_link_poses(const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.size() != shapes_->link_count()) {
    throw std::invalid_argument("FclBody::set_link_poses: poses: wrong size: expected " +
                                std::to_string(shapes_->link_count()) + ", got " +
                                std::to_string(poses.size()));
  }
  const auto& entries = shapes_->entries();
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    objects_[i].object.setTransform(poses[entries[i].link] * entries[i].origin);
    objects_[i].object.computeAABB();
  }
}

void FclBody::set_link_enabled(int link, bool enabled) {
  enabled_.at(link) = enabled;
}

}  // namespace assistive_sim
