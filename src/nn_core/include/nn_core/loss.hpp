#pragma once
// Loss functions.

#include "nn_core/tensor.hpp"

namespace nn_core {

/// mean((prediction - target)^2) over all elements, one fused op (torch.nn.functional.mse_loss).
/// Shapes must be equal; throws std::invalid_argument otherwise.
Tensor mse_loss(const Tensor& prediction, const Tensor& target);

}  // namespace nn_core
