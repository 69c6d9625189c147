#pragma once
// Uniform draws from a std::mt19937_64 with a fixed, portable mapping (the standard library's
// distributions differ between implementations, which would change episodes across platforms).
#include <cstdint>
#include <random>

namespace human_model {

/// U[lo, hi) from the top 53 bits of one engine output.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

/// An index in [0, n), n > 0.
inline int uniform_index(std::mt19937_64& rng, int n) {
  const int index = static_cast<int>(uniform(rng, 0.0, static_cast<double>(n)));
  return index < n ? index : n - 1;
}

}  // namespace human_model
