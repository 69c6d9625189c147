#include "assistive_sim/dependency_check.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/shape/sphere.h>
#include <memory>

namespace assistive_sim {
double bullet_multibody_fall_check(int steps) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  btMultiBody body(0, 1.0, btVector3(0.1, 0.1, 0.1), false, false);
  body.setBasePos(btVector3(0, 0, 1));
  body.finalizeMultiDof();
  world.addMultiBody(&body);
  for (int i = 0; i < steps; ++i) world.stepSimulation(0.02, 0, 0.02);
  const double z = body.getBasePos().z();
  world.removeMultiBody(&body);
  return z;
}

double fcl_sphere_distance_check() {
  auto sphere = std::make_shared<fcl::Sphered>(1.0);
  fcl::CollisionObjectd a(sphere), b(sphere);
  b.setTranslation(fcl::Vector3d(3, 0, 0));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return result.min_distance;
}
}  // namespace assistive_sim
