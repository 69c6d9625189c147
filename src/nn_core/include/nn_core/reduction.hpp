#pragma once
// Sums and means over all elements or along one axis.

#include "nn_core/tensor.hpp"

namespace nn_core {

/// Sum of all elements, a scalar (rank 0).
Tensor sum(const Tensor& x);
/// Sum along `axis` (negative counts from the end); keepdim keeps it as size 1.
Tensor sum(const Tensor& x, int axis, bool keepdim = false);
Tensor mean(const Tensor& x);
Tensor mean(const Tensor& x, int axis, bool keepdim = false);

}  // namespace nn_core
