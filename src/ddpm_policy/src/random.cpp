#include "ddpm_policy/random.hpp"

namespace ddpm_policy {

RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  RowMatrix draws(rows, cols);
  for (Eigen::Index i = 0; i < draws.size(); ++i) draws.data()[i] = rng.normal();
  return draws;
}

}  // namespace ddpm_policy
