#include "nn_core/embedding.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nn_core {

Tensor sinusoidal_embedding(const std::vector<float>& positions, int64_t dim) {
  if (dim < 4 || dim % 2 != 0) {
    throw std::invalid_argument("sinusoidal_embedding: dim must be even and >= 4, got " +
                                std::to_string(dim));
  }
  const int64_t half = dim / 2;
  const double step = std::log(10000.0) / static_cast<double>(half - 1);
  Tensor out = Tensor::empty(Shape{static_cast<int64_t>(positions.size()), dim});
  for (size_t i = 0; i < positions.size(); ++i) {
    float* row = out.data() + static_cast<int64_t>(i) * dim;
    for (int64_t j = 0; j < half; ++j) {
      const float frequency = static_cast<float>(std::exp(-step * static_cast<double>(j)));
      const float angle = positions[i] * frequency;  // float32 product, as torch computes it
      row[j] = std::sin(angle);
      row[half + j] = std::cos(angle);
    }
  }
  return out;
}

}  // namespace nn_core
