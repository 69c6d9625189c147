#include "ddpm_policy/random.hpp"

#include <numeric>
#include <utility>

namespace ddpm_policy {

RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  RowMatrix draws(rows, cols);
  for (Eigen::Index i = 0; i < draws.size(); ++i) draws.data()[i] = rng.normal();
  return draws;
}

Rng epoch_generator(std::uint64_t seed, int epoch) {
  return Rng(seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(epoch + 1)));
}

std::vector<int> shuffled_indices(int count, Rng& rng) {
  std::vector<int> indices(count);
  std::iota(indices.begin(), indices.end(), 0);
  for (int i = count - 1; i > 0; --i) {
    std::swap(indices[i], indices[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  }
  return indices;
}

}  // namespace ddpm_policy
