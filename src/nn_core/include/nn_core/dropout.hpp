#pragma once
// Inverted dropout: the functional op and the module (torch::nn::Dropout), seeded explicitly.

#include "nn_core/generator.hpp"
#include "nn_core/module.hpp"

namespace nn_core {

/// In training, zeroes each element with probability p and scales the rest by 1 / (1 - p); the
/// identity (the same tensor) when !training or p == 0. Throws std::invalid_argument unless
/// 0 <= p < 1.
Tensor dropout(const Tensor& x, float p, bool training, Generator& generator);

class Dropout : public UnaryModule {
 public:
  /// Draws its masks from its own generator, seeded with `seed`; extra_state() holds its state
  /// under "generator".
  explicit Dropout(float p, uint64_t seed = 0);
  /// Active only in training mode (Module::train()).
  Tensor forward(const Tensor& input) override;
  float p() const { return p_; }

 private:
  float p_;
  Generator generator_;
};

}  // namespace nn_core
