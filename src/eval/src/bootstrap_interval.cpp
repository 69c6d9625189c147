#include "eval/bootstrap_interval.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace eval {

Interval bootstrap_mean_interval(const std::vector<double>& values,
                                 const BootstrapRequest& request) {
  if (values.empty()) {
    throw std::invalid_argument("bootstrap_mean_interval: values must not be empty");
  }
  if (request.resamples < 1) {
    throw std::invalid_argument("bootstrap_mean_interval: resamples must be >= 1 (got " +
                                std::to_string(request.resamples) + ")");
  }
  if (!(request.confidence > 0.0 && request.confidence < 1.0)) {
    throw std::invalid_argument("bootstrap_mean_interval: confidence must be in (0, 1) (got " +
                                std::to_string(request.confidence) + ")");
  }
  std::mt19937_64 rng(request.seed);
  // Indices come from the raw 64-bit engine (modulo bias below n / 2^64), which keeps results
  // identical across standard libraries, unlike std::uniform_int_distribution.
  const std::uint64_t n = values.size();
  std::vector<double> means(request.resamples);
  for (double& mean : means) {
    double sum = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) {
      sum += values[static_cast<std::size_t>(rng() % n)];
    }
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double alpha = 1.0 - request.confidence;
  const auto quantile = [&](double q) {
    const double position = q * (means.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, means.size() - 1);
    const double fraction = position - below;
    return means[below] + fraction * (means[above] - means[below]);
  };
  return {quantile(alpha / 2.0), quantile(1.0 - alpha / 2.0)};
}

}  // namespace eval
