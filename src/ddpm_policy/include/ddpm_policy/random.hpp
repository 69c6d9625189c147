#pragma once
// Seeded Gaussian draws shared by training (noise targets) and sampling (x_T, DDPM steps).
#include "ddpm_policy/matrix.hpp"
#include "nn_core/generator.hpp"

namespace ddpm_policy {

/// The one generator type of the package (nn_core's platform-independent xoshiro256**); every
/// random draw takes one explicitly.
using Rng = nn_core::Generator;

/// A (rows, cols) matrix of independent N(0, 1) draws.
RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng);

}  // namespace ddpm_policy
