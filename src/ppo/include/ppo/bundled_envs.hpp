#pragma once
// Lookup of the envs this package ships, by the names the apps and configs use.
#include <string>
#include <vector>

#include "ppo/env.hpp"

namespace ppo {

/// Names accepted by bundled_env_factory(): "pendulum" (Pendulum-v1), "point_reach".
std::vector<std::string> bundled_env_names();

/// Factory of a bundled env; throws std::invalid_argument listing the names for an unknown one.
EnvFactory bundled_env_factory(const std::string& name);

}  // namespace ppo
