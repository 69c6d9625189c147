#pragma once
// What the start-pose tests share: how many pairs of arm configurations differ.
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace assistive_sim::test {

/// The pairs of `arms` (joint angles) whose wrapped difference is longer than `radians`.
inline int distinct_configuration_pairs(const std::vector<Eigen::VectorXd>& arms,
                                        double radians = 0.3) {
  int pairs = 0;
  for (std::size_t a = 0; a < arms.size(); ++a) {
    for (std::size_t b = a + 1; b < arms.size(); ++b) {
      Eigen::VectorXd difference(arms[a].size());
      for (Eigen::Index j = 0; j < difference.size(); ++j) {
        difference[j] = std::remainder(arms[a][j] - arms[b][j], 2 * M_PI);
      }
      pairs += difference.norm() > radians;
    }
  }
  return pairs;
}

}  // namespace assistive_sim::test
