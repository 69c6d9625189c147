#pragma once
// Global gradient-norm clipping (torch.nn.utils.clip_grad_norm_).

#include <vector>

#include "nn_core/tensor.hpp"

namespace nn_core {

/// Scales all gradients by min(1, max_norm / (total_norm + 1e-6)), where total_norm is the L2
/// norm over every parameter's gradient together; returns total_norm (before clipping).
/// Parameters without a gradient are ignored.
double clip_grad_norm_(const std::vector<Tensor>& params, double max_norm);

}  // namespace nn_core
