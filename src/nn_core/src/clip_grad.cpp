#include "nn_core/clip_grad.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "op_support.hpp"

namespace nn_core {

double clip_grad_norm_(const std::vector<Tensor>& params, double max_norm) {
  if (!(max_norm > 0.0)) {
    throw std::invalid_argument("clip_grad_norm_: max_norm must be > 0, got " +
                                std::to_string(max_norm));
  }
  double squared = 0.0;
  for (const Tensor& p : params) {
    if (p.has_grad()) {
      squared += detail::array(p.grad_data(), p.numel()).cast<double>().square().sum();
    }
  }
  const double total = std::sqrt(squared);
  const double coefficient = max_norm / (total + 1e-6);  // torch's epsilon
  if (coefficient < 1.0) {
    for (const Tensor& p : params) {
      if (p.has_grad()) {
        Tensor handle = p;
        detail::array(handle.grad_data(), p.numel()) *= static_cast<float>(coefficient);
      }
    }
  }
  return total;
}

}  // namespace nn_core
