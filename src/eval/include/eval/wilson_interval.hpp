#pragma once
// Wilson score interval for a binomial proportion (Wilson 1927; Newcombe 1998, method 3).

namespace eval {

/// A closed interval [lower, upper].
struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

/// The two-sided 95 % standard normal quantile, z_{0.975}.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval of `successes` out of `trials` without continuity correction.
/// Throws std::invalid_argument unless 0 <= successes <= trials, trials > 0 and z > 0.
Interval wilson_interval(int successes, int trials, double z = kZ95);

}  // namespace eval
