#pragma once
// Running observation normalisation (gymnasium NormalizeObservation + clip, SB3 VecNormalize):
// o_n = clip((o - mean) / sqrt(var + eps), -clip, clip). Part of the policy: saved with it.
#include <cstddef>

#include "ppo/running_mean_std.hpp"

namespace ppo {

class ObservationNormalizer {
 public:
  /// A disabled normalizer passes observations through unchanged.
  ObservationNormalizer(std::size_t size, bool enabled, double clip = 10.0, double epsilon = 1e-8);

  bool enabled() const { return enabled_; }
  std::size_t size() const { return stats_.size(); }
  /// Merges rows x size() observations into the statistics (no-op when disabled).
  void update(const float* observations, std::size_t rows);
  /// Writes the normalised rows into out (may alias observations).
  void normalize(const float* observations, std::size_t rows, float* out) const;

  const RunningMeanStd& stats() const { return stats_; }
  RunningMeanStd& stats() { return stats_; }

 private:
  bool enabled_;
  double clip_;
  double epsilon_;
  RunningMeanStd stats_;
};

}  // namespace ppo
