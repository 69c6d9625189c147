#pragma once
// Seeded Gaussian draws shared by training (noise targets) and sampling (x_T, DDPM steps).
#include <cstdint>
#include <vector>

#include "ddpm_policy/matrix.hpp"
#include "nn_core/generator.hpp"

namespace ddpm_policy {

/// The one generator type of the package (nn_core's platform-independent xoshiro256**); every
/// random draw takes one explicitly.
using Rng = nn_core::Generator;

/// A (rows, cols) matrix of independent N(0, 1) draws.
RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng);

/// The generator of one training epoch: a pure function of (seed, epoch), so a run resumed at an
/// epoch boundary draws exactly what an uninterrupted one does.
Rng epoch_generator(std::uint64_t seed, int epoch);

/// 0 .. count-1 in a Fisher-Yates order drawn from `rng`.
std::vector<int> shuffled_indices(int count, Rng& rng);

}  // namespace ddpm_policy
