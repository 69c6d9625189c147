#pragma once
// Named tensors as saved and loaded: module parameters, optimiser state, any stats a user keeps.

#include <map>
#include <string>

#include "nn_core/tensor.hpp"

namespace nn_core {

/// Tensors by dotted name ("0.weight", "decoder.layers.1.norm1.bias").
using StateDict = std::map<std::string, Tensor>;
/// Free-form string pairs stored beside the tensors (safetensors' "__metadata__").
using Metadata = std::map<std::string, std::string>;

/// Tensors plus metadata: what one safetensors file holds.
struct Checkpoint {
  StateDict tensors;
  Metadata metadata;
};

}  // namespace nn_core
