#include "assistive_sim/bullet_shapes.hpp"

#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {

BulletShapes::BulletShapes(const BodyDescription& body, bool in_com_frame, double margin) {
  const btScalar bt_margin = static_cast<btScalar>(margin);
  for (const LinkDescription& link : body.links) {
    if (link.collision.empty()) {
      link_shapes_.push_back(nullptr);
      continue;
    }
    const Eigen::Isometry3d frame_inverse =
        in_com_frame ? link.com_frame.inverse() : Eigen::Isometry3d::Identity();
    auto compound =
        std::make_unique<btCompoundShape>(true, static_cast<int>(link.collision.size()));
    for (const Shape& shape : link.collision) {
      std::unique_ptr<btCollisionShape> child;
      switch (shape.type) {
        case ShapeType::kSphere:
          child = std::make_unique<btSphereShape>(static_cast<btScalar>(shape.radius));
          break;
        case ShapeType::kBox:
          child = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(0.5 * shape.box_size)));
          break;
        case ShapeType::kCylinder:
          child = std::make_unique<btCylinderShapeZ>(
              btVector3(shape.radius, shape.radius, 0.5 * shape.length));
          break;
        case ShapeType::kCapsule:
          child = std::make_unique<btCapsuleShapeZ>(static_cast<btScalar>(shape.radius),
                                                    static_cast<btScalar>(shape.length));
          break;
        case ShapeType::kConvexHull: {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const auto& v : shape.hull->vertices) hull->addPoint(to_bullet(v), false);
          hull->recalcLocalAabb();
          child = std::move(hull);
          break;
        }
      }
      // Spheres and capsules keep their radius as margin; the rest get PyBullet's small margin.
      if (shape.type != ShapeType::kSphere && shape.type != ShapeType::kCapsule) {
        child->setMargin(bt_margin);
      }
      compound->addChildShape(to_bullet(frame_inverse * shape.origin), child.get());
      owned_.push_back(std::move(child));
    }
    compound->setMargin(bt_margin);
    link_shapes_.push_back(compound.get());
    owned_.push_back(std::move(compound));
  }
}

}  // namespace assistive_sim
