#include "assistive_sim/action_noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace assistive_sim {

ActionNoise::ActionNoise(double sigma, std::uint64_t seed) : sigma_(sigma), rng_(seed) {
  if (!std::isfinite(sigma) || sigma < 0.0) {
    throw std::invalid_argument("action noise: sigma must be finite and >= 0 (got " +
                                std::to_string(sigma) + ")");
  }
}

void ActionNoise::perturb(Eigen::VectorXd& action) {
  if (sigma_ == 0.0) return;
  for (Eigen::Index i = 0; i < action.size(); ++i) action[i] += sigma_ * normal_(rng_);
}

}  // namespace assistive_sim
