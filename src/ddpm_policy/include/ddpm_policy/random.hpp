#pragma once
// Seeded Gaussian draws shared by training (noise targets) and sampling (x_T, DDPM steps).
#include <random>

#include "ddpm_policy/matrix.hpp"

namespace ddpm_policy {

/// The one generator type of the package; every random draw takes one explicitly.
using Rng = std::mt19937_64;

/// A (rows, cols) matrix of independent N(0, 1) draws.
RowMatrix standard_normal(Eigen::Index rows, Eigen::Index cols, Rng& rng);

}  // namespace ddpm_policy
