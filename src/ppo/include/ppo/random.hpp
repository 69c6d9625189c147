#pragma once
// Seeded random numbers whose whole state is four words, so a checkpoint restores it exactly.
#include <array>
#include <cstdint>

namespace ppo {

/// Mixes two words into a well-spread seed (splitmix64 finaliser); used to derive per-env and
/// per-episode seeds from one run seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

/// xoshiro256** generator seeded through splitmix64. Unlike std::normal_distribution its outputs
/// are the same with every standard library, and normal() keeps no cached value.
class Random {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit Random(std::uint64_t seed);

  std::uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Standard normal (Box-Muller, one output per two uniforms).
  double normal();
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

  const State& state() const { return state_; }
  void set_state(const State& state);

 private:
  State state_;
};

}  // namespace ppo
