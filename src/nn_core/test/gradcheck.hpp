#pragma once
// Finite-difference gradient check shared by the op and module tests.

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "nn_core/tensor.hpp"

namespace nn_core::testing {

struct GradcheckOptions {
  double eps = 3e-3;   // central-difference step (float32 forward passes)
  double atol = 3e-3;  // |analytic - numeric| <= atol + rtol * |numeric|
  double rtol = 1e-2;
  uint64_t seed = 7;  // for the random output weighting
};

/// Compares the autograd gradient of L = sum(f(inputs) * W), W a fixed random tensor, with central
/// differences of L in every element of every input that requires grad. Inputs that do not
/// require grad are held constant.
::testing::AssertionResult gradcheck(const std::function<Tensor(const std::vector<Tensor>&)>& f,
                                     const std::vector<Tensor>& inputs,
                                     const GradcheckOptions& options = {});

/// A tensor of normal values that requires grad.
Tensor random_input(const Shape& shape, Generator& generator, float scale = 1.0f);
/// As random_input, with every value at least `margin` away from each kink (for relu, abs,
/// clamp, min/max tests).
Tensor random_input_away_from(const Shape& shape, Generator& generator,
                              const std::vector<float>& kinks, float margin = 0.05f);

}  // namespace nn_core::testing
