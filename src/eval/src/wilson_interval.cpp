#include "eval/wilson_interval.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eval {

Interval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) {
    throw std::invalid_argument("wilson_interval: trials must be > 0 (got " +
                                std::to_string(trials) + ")");
  }
  if (successes < 0 || successes > trials) {
    throw std::invalid_argument("wilson_interval: successes must be in [0, " +
                                std::to_string(trials) + "] (got " + std::to_string(successes) +
                                ")");
  }
  if (!(z > 0.0)) {
    throw std::invalid_argument("wilson_interval: z must be > 0 (got " + std::to_string(z) + ")");
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half_width = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  // The bounds are exactly 0 and 1 at the extremes; clamping removes rounding noise there.
  return {std::max(0.0, successes == 0 ? 0.0 : centre - half_width),
          std::min(1.0, successes == trials ? 1.0 : centre + half_width)};
}

}  // namespace eval
