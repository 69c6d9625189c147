#pragma once
// The one source of randomness in nn_core: an explicitly seeded, platform-independent generator.

#include <cstdint>
#include <string>

namespace nn_core {

/// xoshiro256** seeded through splitmix64. Its uniform and normal draws are computed here, not by
/// <random> distributions, so a seed gives the same numbers with every standard library.
class Generator {
 public:
  explicit Generator(uint64_t seed);

  uint64_t next_u64();
  /// Uniform in [0, 1) with 24 random bits.
  float uniform();
  /// Fills out[0, count) with what `count` calls of uniform() would return, in order (faster).
  void fill_uniform(float* out, int64_t count);
  /// Uniform in [0, 1) with 53 random bits.
  double uniform_double();
  /// Standard normal by the Box-Muller transform (the second draw of each pair is cached).
  float normal();
  /// Uniform integer in [0, bound); bound must be > 0.
  uint64_t below(uint64_t bound);

  /// The whole state (xoshiro words and the cached normal) as text, for checkpoints: a generator
  /// given it with set_state continues with exactly the numbers this one would draw next.
  std::string state() const;
  /// Restores what state() returned. Throws std::invalid_argument, leaving this generator
  /// unchanged, unless `state` is such a text with a nonzero xoshiro state.
  void set_state(const std::string& state);

 private:
  uint64_t state_[4];
  bool has_spare_normal_ = false;
  float spare_normal_ = 0.0f;
};

}  // namespace nn_core
