#include "ddpm_policy/random.hpp"

namespace ddpm_policy {

RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  RowMatrix draws(rows, cols);
  for (Eigen::Index i = 0; i < draws.size(); ++i) draws.data()[i] = normal(rng);
  return draws;
}

}  // namespace ddpm_policy
