#pragma once
// Position and timestep embeddings.

#include <vector>

#include "nn_core/tensor.hpp"

namespace nn_core {

/// Diffusion Policy's SinusoidalPosEmb: for each position p, [sin(p f_j), cos(p f_j)] with
/// f_j = exp(-j log(10000) / (dim/2 - 1)), j < dim/2. Returns (positions, dim), no gradient.
/// Throws std::invalid_argument unless dim is even and >= 4.
Tensor sinusoidal_embedding(const std::vector<float>& positions, int64_t dim);

}  // namespace nn_core
