#pragma once
// In-place initialisers (torch::nn::init); every random one takes an explicit generator.

#include "nn_core/generator.hpp"
#include "nn_core/tensor.hpp"

namespace nn_core::init {

/// A (semi-)orthogonal matrix times gain, as torch.nn.init.orthogonal_: the tensor is viewed as
/// (size(0), numel / size(0)); rows are orthonormal if fewer than columns, else columns are.
void orthogonal_(Tensor& tensor, float gain, Generator& generator);
/// Uniform in +-gain * sqrt(6 / (fan_in + fan_out)), fan_in = size(1), fan_out = size(0) for a
/// matrix (torch.nn.init.xavier_uniform_); needs rank >= 2.
void xavier_uniform_(Tensor& tensor, float gain, Generator& generator);
void normal_(Tensor& tensor, float mean, float std, Generator& generator);
void uniform_(Tensor& tensor, float low, float high, Generator& generator);
void constant_(Tensor& tensor, float value);
void zeros_(Tensor& tensor);
void ones_(Tensor& tensor);

}  // namespace nn_core::init
