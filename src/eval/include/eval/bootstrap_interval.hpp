#pragma once
// Percentile bootstrap interval of a sample mean (Efron and Tibshirani 1993, ch. 13).
#include <cstdint>
#include <vector>

#include "eval/wilson_interval.hpp"

namespace eval {

/// Options of the bootstrap; set field by field.
struct BootstrapRequest {
  int resamples = 2000;      // enough for stable 95 % percentile bounds (Efron and Tibshirani)
  double confidence = 0.95;  // two-sided coverage
  std::uint64_t seed = 0;    // the resampling generator's seed; equal seeds give equal intervals
};

/// Percentile bootstrap interval of the mean of `values`.
/// Throws std::invalid_argument if `values` is empty, resamples < 1 or confidence not in (0, 1).
Interval bootstrap_mean_interval(const std::vector<double>& values,
                                 const BootstrapRequest& request);

}  // namespace eval
