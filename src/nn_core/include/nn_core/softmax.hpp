#pragma once
// Softmax over the last axis, optionally with a boolean mask.

#include "nn_core/tensor.hpp"

namespace nn_core {

/// exp(x - max) / sum over the last axis.
Tensor softmax(const Tensor& x);

/// Softmax over the last axis where entries with a nonzero mask value are excluded (weight 0),
/// the convention of torch's boolean attn_mask (true = not allowed). `mask` has the shape of x's
/// trailing dimensions (e.g. (T, S) for x (B, H, T, S)) and is broadcast over the leading ones.
/// A row with every entry masked gives all zeros (torch gives NaN). For an additive float mask
/// use softmax(x + mask).
Tensor masked_softmax(const Tensor& x, const Tensor& mask);

}  // namespace nn_core
