#include "assistive_sim/bullet_shapes.hpp"

#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {
namespace {

/// A sphere whose bounding box is padded: compound shapes (the spoon) only test children whose
/// box overlaps it, so the padding lets speculative contacts form before a fast particle arrives.
class PaddedSphereShape final : public btSphereShape {
 public:
  PaddedSphereShape(btScalar radius, btScalar padding) : btSphereShape(radius), padding_(padding) {}
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override {
    btSphereShape::getAabb(t, aabb_min, aabb_max);
    aabb_min -= btVector3(padding_, padding_, padding_);
    aabb_max += btVector3(padding_, padding_, padding_);
  }

 private:
  btScalar padding_;
};

/// `hull_frame` places a convex hull's vertices (identity: in the shape frame).
std::unique_ptr<btCollisionShape> make_primitive(
    const Shape& shape, btScalar margin, btScalar sphere_padding,
    const Eigen::Isometry3d& hull_frame = Eigen::Isometry3d::Identity()) {
  std::unique_ptr<btCollisionShape> out;
  switch (shape.type) {
    case ShapeType::kSphere:
      if (sphere_padding > 0) {
        out = std::make_unique<PaddedSphereShape>(static_cast<btScalar>(shape.radius),
                                                  sphere_padding);
      } else {
        out = std::make_unique<btSphereShape>(static_cast<btScalar>(shape.radius));
      }
      break;
    case ShapeType::kBox:
      out = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(0.5 * shape.box_size)));
      break;
    case ShapeType::kCylinder:
      out = std::make_unique<btCylinderShapeZ>(
          btVector3(shape.radius, shape.radius, 0.5 * shape.length));
      break;
    case ShapeType::kCapsule:
      out = std::make_unique<btCapsuleShapeZ>(static_cast<btScalar>(shape.radius),
                                              static_cast<btScalar>(shape.length));
      break;
    case ShapeType::kConvexHull: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : shape.hull->vertices) hull->addPoint(to_bullet(hull_frame * v), false);
      hull->recalcLocalAabb();
      out = std::move(hull);
      break;
    }
  }
  // Spheres and capsules keep their radius as margin; the rest get PyBullet's small margin.
  if (shape.type != ShapeType::kSphere && shape.type != ShapeType::kCapsule) {
    out->setMargin(margin);
  }
  return out;
}

}  // namespace

BulletShapes::BulletShapes(const BodyDescription& body, bool in_com_frame, double margin,
                           double sphere_padding) {
  const btScalar bt_margin = static_cast<btScalar>(margin);
  const btScalar padding = static_cast<btScalar>(sphere_padding);
  for (const LinkDescription& link : body.links) {
    if (link.collision.empty()) {
      link_shapes_.push_back(nullptr);
      continue;
    }
    const Eigen::Isometry3d frame_inverse =
        in_com_frame ? link.com_frame.inverse() : Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d first = frame_inverse * link.collision.front().origin;
    if (link.collision.size() == 1 && first.isApprox(Eigen::Isometry3d::Identity())) {
      // A lone centred shape is used directly: convex bodies then get Bullet's specialised
      // algorithms and continuous collision, which a compound disables.
      owned_.push_back(make_primitive(link.collision.front(), bt_margin, padding));
      link_shapes_.push_back(owned_.back().get());
      continue;
    }
    if (link.collision.size() == 1 && link.collision.front().type == ShapeType::kConvexHull) {
      // A lone hull off the frame is the same hull with its vertices moved: cheaper to collide
      // than a compound of one child (compound-compound pairs were a tenth of a step).
      owned_.push_back(make_primitive(link.collision.front(), bt_margin, padding, first));
      link_shapes_.push_back(owned_.back().get());
      continue;
    }
    auto compound =
        std::make_unique<btCompoundShape>(true, static_cast<int>(link.collision.size()));
    for (const Shape& shape : link.collision) {
      owned_.push_back(make_primitive(shape, bt_margin, 0));
      compound->addChildShape(to_bullet(frame_inverse * shape.origin), owned_.back().get());
    }
    compound->setMargin(bt_margin);
    link_shapes_.push_back(compound.get());
    owned_.push_back(std::move(compound));
  }
}

}  // namespace assistive_sim
