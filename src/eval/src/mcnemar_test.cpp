#include "eval/mcnemar_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eval {

namespace {

// P[X <= k] for X ~ Binomial(n, 1/2), summed in log space so that n in the thousands is exact
// to double precision.
double binomial_half_cdf(int k, int n) {
  const double log_half_n = n * std::log(0.5);
  double cdf = 0.0;
  for (int i = 0; i <= k; ++i) {
    const double log_choose =
        std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    cdf += std::exp(log_choose + log_half_n);
  }
  return cdf;
}

}  // namespace

McNemarResult mcnemar_exact(int only_first, int only_second) {
  if (only_first < 0 || only_second < 0) {
    throw std::invalid_argument("mcnemar_exact: discordant counts must be >= 0 (got " +
                                std::to_string(only_first) + " and " + std::to_string(only_second) +
                                ")");
  }
  McNemarResult result;
  result.only_first = only_first;
  result.only_second = only_second;
  const int discordant = only_first + only_second;
  if (discordant > 0) {
    result.p_value =
        std::min(1.0, 2.0 * binomial_half_cdf(std::min(only_first, only_second), discordant));
  }
  return result;
}

McNemarResult mcnemar_exact(const std::vector<bool>& first, const std::vector<bool>& second) {
  if (first.size() != second.size() || first.empty()) {
    throw std::invalid_argument(
        "mcnemar_exact: outcome vectors must be paired and non-empty (got sizes " +
        std::to_string(first.size()) + " and " + std::to_string(second.size()) + ")");
  }
  int only_first = 0;
  int only_second = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    only_first += first[i] && !second[i];
    only_second += !first[i] && second[i];
  }
  return mcnemar_exact(only_first, only_second);
}

}  // namespace eval
