#pragma once
// A small Bullet scene for renderer and recording tests: a box "robot", a sphere "human" and a
// small "food" sphere that can be moved or taken out of the world, plus a "mouth" marker.
#include <btBulletCollisionCommon.h>

#include "assistive_sim/bullet_world.hpp"
#include "assistive_sim/scene_view.hpp"

namespace eval::test {

class ToyScene {
 public:
  ToyScene()
      : world_(assistive_sim::WorldConfig{}),
        box_(btVector3(0.2, 0.2, 0.2)),
        sphere_(0.15),
        food_shape_(0.05) {
    add(robot_, box_, {0, 0}, Eigen::Vector3d(0.5, 0, 0.5));
    add(human_, sphere_, {1, 0}, Eigen::Vector3d(-0.5, 0, 0.5));
    add(food_, food_shape_, {2, 0}, Eigen::Vector3d(0, 0, 1.0));
  }
  ~ToyScene() {
    for (btCollisionObject* object : {&robot_, &human_, &food_}) {
      if (object->getBroadphaseHandle() != nullptr) world_.dynamics().removeCollisionObject(object);
    }
  }

  assistive_sim::SceneView view() const {
    assistive_sim::SceneView view;
    view.world = &world_;
    view.entity_categories = {"robot", "human", "food"};
    view.markers.push_back({"mouth", Eigen::Vector3d(-0.5, -0.2, 0.55), 0.03});
    return view;
  }
  void move_food(const Eigen::Vector3d& position) { place(food_, position); }
  void remove_food() { world_.dynamics().removeCollisionObject(&food_); }
  static Eigen::Vector3d robot_position() { return {0.5, 0, 0.5}; }
  static Eigen::Vector3d human_position() { return {-0.5, 0, 0.5}; }

 private:
  void add(btCollisionObject& object, btCollisionShape& shape, assistive_sim::ColliderTag tag,
           const Eigen::Vector3d& position) {
    object.setCollisionShape(&shape);
    place(object, position);
    assistive_sim::World::tag(object, tag);
    world_.dynamics().addCollisionObject(&object);
  }
  static void place(btCollisionObject& object, const Eigen::Vector3d& position) {
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(position.x(), position.y(), position.z()));
    object.setWorldTransform(pose);
  }

  assistive_sim::World world_;
  btBoxShape box_;
  btSphereShape sphere_;
  btSphereShape food_shape_;
  btCollisionObject robot_, human_, food_;
};

}  // namespace eval::test
