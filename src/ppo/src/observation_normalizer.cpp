#include "ppo/observation_normalizer.hpp"

#include <algorithm>
#include <cmath>

namespace ppo {

ObservationNormalizer::ObservationNormalizer(std::size_t size, bool enabled, double clip,
                                             double epsilon)
    : enabled_(enabled), clip_(clip), epsilon_(epsilon), stats_(size) {}

void ObservationNormalizer::update(const float* observations, std::size_t rows) {
  if (enabled_) stats_.update(observations, rows);
}

void ObservationNormalizer::normalize(const float* observations, std::size_t rows,
                                      float* out) const {
  const std::size_t n = size();
  if (!enabled_) {
    std::copy(observations, observations + rows * n, out);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double mean = stats_.mean()[i];
    const double inv_std = 1.0 / std::sqrt(stats_.var()[i] + epsilon_);
    for (std::size_t r = 0; r < rows; ++r) {
      const double z = (observations[r * n + i] - mean) * inv_std;
      out[r * n + i] = static_cast<float>(std::clamp(z, -clip_, clip_));
    }
  }
}

}  // namespace ppo
