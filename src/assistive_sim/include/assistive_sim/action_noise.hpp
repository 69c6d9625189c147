#pragma once
// Gaussian noise on a policy's actions, as a stochastic policy's exploration adds it: how much
// imprecision a controller tolerates before the task fails (assistive_sim_rollout --action-noise).
#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace assistive_sim {

class ActionNoise {
 public:
  /// Throws std::invalid_argument naming the value unless sigma is finite and >= 0.
  ActionNoise(double sigma, std::uint64_t seed);
  /// Adds an independent N(0, sigma^2) draw to each component; the env then clips the action to
  /// its bounds, as it clips a Gaussian policy's sample. Sigma 0 leaves the action as it is.
  void perturb(Eigen::VectorXd& action);
  double sigma() const { return sigma_; }

 private:
  double sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace assistive_sim
