#include "ppo/bundled_envs.hpp"

#include <stdexcept>

#include "ppo/pendulum.hpp"
#include "ppo/point_reach.hpp"

namespace ppo {

std::vector<std::string> bundled_env_names() {
  return {"pendulum", "point_reach"};
}

EnvFactory bundled_env_factory(const std::string& name) {
  if (name == "pendulum") return [] { return std::make_unique<Pendulum>(); };
  if (name == "point_reach") return [] { return std::make_unique<PointReach>(); };
  std::string known;
  for (const auto& n : bundled_env_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown env '" + name + "' (expected one of: " + known + ")");
}

}  // namespace ppo
