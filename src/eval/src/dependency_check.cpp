#include "eval/dependency_check.hpp"

#include "assistive_sim/dependency_check.hpp"

namespace eval {
double assistive_sim_link_check() {
  return assistive_sim::fcl_sphere_distance_check();
}
}  // namespace eval
