#pragma once
// Ops that rearrange values: reshape, permute/transpose, slice, concatenation, row gathering.
// Each returns a new contiguous tensor (no aliasing views) and is differentiable.

#include <vector>

#include "nn_core/tensor.hpp"

namespace nn_core {

/// Same values in a new shape of equal numel; one dimension may be -1 (inferred).
Tensor reshape(const Tensor& x, const std::vector<int64_t>& dims);
/// Removes dimension `axis`, which must have size 1.
Tensor squeeze(const Tensor& x, int axis);
/// Inserts a dimension of size 1 before position `axis` (-1 appends).
Tensor unsqueeze(const Tensor& x, int axis);
/// Reorders dimensions: result dimension i is input dimension order[i].
Tensor permute(const Tensor& x, const std::vector<int>& order);
/// Swaps two dimensions.
Tensor transpose(const Tensor& x, int axis0, int axis1);
/// Elements [start, end) along `axis`.
Tensor slice(const Tensor& x, int axis, int64_t start, int64_t end);
/// Concatenation along `axis`; all other dimensions must agree.
Tensor cat(const std::vector<Tensor>& tensors, int axis);
/// Rows (entries along axis 0) picked by `indices`, repeats allowed (torch.index_select(x, 0, i)).
Tensor index_select(const Tensor& x, const std::vector<int64_t>& indices);

}  // namespace nn_core
