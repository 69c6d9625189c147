#pragma once
// Derivation of every seed of a run from the one seed in the Config. Randomness in the package
// comes from nn_core::Generator objects seeded this way, so none of them needs saving: a
// checkpoint at an update boundary restores them from the seed and the update counter.
#include <cstdint>

namespace ppo {

/// Mixes a stream number into a seed (splitmix64 finaliser applied twice).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

/// Streams of one run seed (arbitrary distinct constants).
enum class SeedStream : std::uint64_t {
  kNetworkInit = 0x696e6974,  // "init": orthogonal initialisation of the networks
  kEnvs = 0x656e7673,         // "envs": reset seeds of the training envs
  kIteration = 0x69746572,    // "iter": action noise and minibatch shuffling of one update
};

inline std::uint64_t stream_seed(std::uint64_t seed, SeedStream stream) {
  return mix_seed(seed, static_cast<std::uint64_t>(stream));
}

}  // namespace ppo
