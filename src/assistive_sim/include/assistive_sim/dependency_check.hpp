#pragma once
// Proves the package's third-party dependencies are found and linked (replaced as the package grows).
namespace assistive_sim {
/// Drops a one-link Bullet multibody for `steps` 0.02 s steps under gravity and returns its base z.
double bullet_multibody_fall_check(int steps);
/// Distance between two unit spheres 3 m apart, by an FCL distance query (expected 1 m).
double fcl_sphere_distance_check();
}  // namespace assistive_sim
