#pragma once
// Exact McNemar test on paired binary outcomes (McNemar 1947; the exact binomial form).
#include <vector>

namespace eval {

/// Discordant pair counts and the two-sided exact p-value.
struct McNemarResult {
  int only_first = 0;   // pairs where the first policy succeeded and the second failed
  int only_second = 0;  // pairs where the second policy succeeded and the first failed
  double p_value = 1.0;
};

/// Exact two-sided McNemar test: p = min(1, 2 P[X <= min(b, c)]) with X ~ Binomial(b + c, 1/2).
/// `first[i]` and `second[i]` are the outcomes of the two policies on the same episode seed.
/// Throws std::invalid_argument if the vectors differ in length or are empty.
McNemarResult mcnemar_exact(const std::vector<bool>& first, const std::vector<bool>& second);

/// The same test from the discordant counts b and c (both >= 0).
McNemarResult mcnemar_exact(int only_first, int only_second);

}  // namespace eval
