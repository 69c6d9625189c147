#include "assistive_sim/scene_view.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <stdexcept>

#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {
namespace {

/// Points on a circle of `radius` around `axis` (0, 1, 2) at `height` along it.
void add_ring(int axis, double radius, double height, int segments,
              std::vector<btVector3>& points) {
  for (int i = 0; i < segments; ++i) {
    const double angle = 2 * M_PI * i / segments;
    btVector3 p(0, 0, 0);
    p[(axis + 1) % 3] = static_cast<btScalar>(radius * std::cos(angle));
    p[(axis + 2) % 3] = static_cast<btScalar>(radius * std::sin(angle));
    p[axis] = static_cast<btScalar>(height);
    points.push_back(p);
  }
}

/// A hemisphere-capped stretch along `axis`: a sphere for half_length 0, a capsule otherwise.
void add_capsule(int axis, double radius, double half_length, int segments,
                 std::vector<btVector3>& points) {
  const int rings = std::max(2, segments / 4);  // per hemisphere, pole excluded
  for (int side = -1; side <= 1; side += 2) {
    btVector3 pole(0, 0, 0);
    pole[axis] = static_cast<btScalar>(side * (half_length + radius));
    points.push_back(pole);
    for (int r = 0; r < rings; ++r) {
      const double polar = 0.5 * M_PI * r / rings;  // 0 at the equator
      add_ring(axis, radius * std::cos(polar), side * (half_length + radius * std::sin(polar)),
               segments, points);
    }
  }
}

/// The convex hull of `points` appended to `mesh` through `transform`, faces fanned into
/// triangles that turn counter-clockwise seen from outside. The hull computer only gives the
/// topology: its vertices are quantised, so the corners are the exact input points.
void append_hull(const std::vector<btVector3>& points, const btTransform& transform,
                 TriangleMesh& mesh) {
  if (points.size() < 4) return;
  btConvexHullComputer hull;
  hull.compute(&points[0].x(), sizeof(btVector3), static_cast<int>(points.size()), 0, 0);
  if (hull.vertices.size() < 4) return;  // degenerate (flat) hull: nothing to see
  std::vector<btVector3> corners;
  corners.reserve(hull.vertices.size());
  btVector3 centre(0, 0, 0);
  for (int i = 0; i < hull.vertices.size(); ++i) {
    corners.push_back(points[hull.original_vertex_index[i]]);
    centre += corners.back();
  }
  centre /= static_cast<btScalar>(corners.size());
  const int base = static_cast<int>(mesh.vertices.size());
  for (const btVector3& corner : corners) {
    const btVector3 v = transform * corner;
    mesh.vertices.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()),
                               static_cast<float>(v.z()));
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const int first = start->getSourceVertex();
    for (const btConvexHullComputer::Edge* edge = start->getNextEdgeOfFace();
         edge->getTargetVertex() != first; edge = edge->getNextEdgeOfFace()) {
      int a = first, b = edge->getSourceVertex(), c = edge->getTargetVertex();
      const btVector3 normal = (corners[b] - corners[a]).cross(corners[c] - corners[a]);
      if (normal.dot(corners[a] - centre) < 0) std::swap(b, c);
      mesh.triangles.emplace_back(base + a, base + b, base + c);
    }
  }
}

void append_shape(const btCollisionShape& shape, const btTransform& transform, int segments,
                  TriangleMesh& mesh) {
  std::vector<btVector3> points;
  switch (shape.getShapeType()) {
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto& compound = static_cast<const btCompoundShape&>(shape);
      for (int i = 0; i < compound.getNumChildShapes(); ++i) {
        append_shape(*compound.getChildShape(i), transform * compound.getChildTransform(i),
                     segments, mesh);
      }
      return;
    }
    case BOX_SHAPE_PROXYTYPE: {
      const btVector3 h = static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin();
      for (int i = 0; i < 8; ++i) {
        points.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
      }
      break;
    }
    case SPHERE_SHAPE_PROXYTYPE:
      add_capsule(2, static_cast<const btSphereShape&>(shape).getRadius(), 0, segments, points);
      break;
    case CAPSULE_SHAPE_PROXYTYPE: {
      const auto& capsule = static_cast<const btCapsuleShape&>(shape);
      add_capsule(capsule.getUpAxis(), capsule.getRadius(), capsule.getHalfHeight(), segments,
                  points);
      break;
    }
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto& cylinder = static_cast<const btCylinderShape&>(shape);
      const int axis = cylinder.getUpAxis();
      const btVector3 h = cylinder.getHalfExtentsWithMargin();
      add_ring(axis, h[(axis + 1) % 3], -h[axis], segments, points);
      add_ring(axis, h[(axis + 1) % 3], h[axis], segments, points);
      break;
    }
    case CONVEX_HULL_SHAPE_PROXYTYPE: {
      const auto& hull = static_cast<const btConvexHullShape&>(shape);
      const btVector3 scaling = hull.getLocalScaling();
      for (int i = 0; i < hull.getNumPoints(); ++i) {
        points.push_back(hull.getUnscaledPoints()[i] * scaling);
      }
      break;
    }
    default:
      throw std::invalid_argument(std::string("shape_mesh: unsupported Bullet shape '") +
                                  shape.getName() +
                                  "' (expected box, sphere, capsule, cylinder, convex hull or "
                                  "compound)");
  }
  append_hull(points, transform, mesh);
}

}  // namespace

std::vector<SceneObject> scene_objects(const SceneView& view) {
  if (view.world == nullptr) {
    throw std::invalid_argument("scene_objects: the scene view has no world (task not rendered)");
  }
  const btCollisionObjectArray& colliders = view.world->dynamics().getCollisionObjectArray();
  std::vector<SceneObject> objects;
  objects.reserve(colliders.size());
  for (int i = 0; i < colliders.size(); ++i) {
    const btCollisionObject& collider = *colliders[i];
    const ColliderTag tag = World::tag_of(collider);
    if (tag.entity < 0 || tag.entity >= static_cast<int>(view.entity_categories.size()) ||
        view.entity_categories[tag.entity].empty()) {
      continue;
    }
    SceneObject object;
    object.collider = &collider;
    object.entity = tag.entity;
    object.link = tag.link;
    object.category = view.entity_categories[tag.entity];
    object.pose = from_bullet(collider.getWorldTransform());
    objects.push_back(std::move(object));
  }
  return objects;
}

TriangleMesh shape_mesh(const btCollisionShape& shape, int segments) {
  if (segments < 3) {
    throw std::invalid_argument("shape_mesh: segments must be >= 3 (got " +
                                std::to_string(segments) + ")");
  }
  TriangleMesh mesh;
  btTransform identity;
  identity.setIdentity();
  append_shape(shape, identity, segments, mesh);
  return mesh;
}

TriangleMesh collider_mesh(const btCollisionObject& collider, int segments) {
  return shape_mesh(*collider.getCollisionShape(), segments);
}

}  // namespace assistive_sim
