#include "nn_core/init.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nn_core::init {

void orthogonal_(Tensor& tensor, float gain, Generator& generator) {
  if (!tensor.defined() || tensor.dim() < 2) {
    throw std::invalid_argument("init::orthogonal_: needs a tensor of rank >= 2, got " +
                                (tensor.defined() ? tensor.shape().str() : std::string("none")));
  }
  const int64_t rows = tensor.size(0);
  const int64_t cols = tensor.numel() / rows;
  // As torch: QR of a tall Gaussian matrix, signs fixed by diag(R) so the result is uniform
  // (Haar) over orthogonal matrices; transposed when the tensor is wide.
  const int64_t tall = std::max(rows, cols);
  const int64_t narrow = std::min(rows, cols);
  Eigen::MatrixXd flat(tall, narrow);
  for (int64_t i = 0; i < tall; ++i) {
    for (int64_t j = 0; j < narrow; ++j) flat(i, j) = generator.normal();
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(flat);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, narrow);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(narrow).triangularView<Eigen::Upper>();
  for (int64_t j = 0; j < narrow; ++j) {
    if (r(j, j) < 0) q.col(j) *= -1.0;
  }
  float* out = tensor.data();
  for (int64_t i = 0; i < rows; ++i) {
    for (int64_t j = 0; j < cols; ++j) {
      const double v = rows >= cols ? q(i, j) : q(j, i);
      out[i * cols + j] = static_cast<float>(gain * v);
    }
  }
}

void xavier_uniform_(Tensor& tensor, float gain, Generator& generator) {
  if (!tensor.defined() || tensor.dim() < 2) {
    throw std::invalid_argument("init::xavier_uniform_: needs a tensor of rank >= 2, got " +
                                (tensor.defined() ? tensor.shape().str() : std::string("none")));
  }
  const int64_t receptive = tensor.numel() / (tensor.size(0) * tensor.size(1));
  const double fan_in = static_cast<double>(tensor.size(1) * receptive);
  const double fan_out = static_cast<double>(tensor.size(0) * receptive);
  const float bound = static_cast<float>(gain * std::sqrt(6.0 / (fan_in + fan_out)));
  uniform_(tensor, -bound, bound, generator);
}

void normal_(Tensor& tensor, float mean, float std, Generator& generator) {
  float* p = tensor.data();
  for (int64_t i = 0; i < tensor.numel(); ++i) p[i] = mean + std * generator.normal();
}

void uniform_(Tensor& tensor, float low, float high, Generator& generator) {
  float* p = tensor.data();
  for (int64_t i = 0; i < tensor.numel(); ++i) p[i] = low + (high - low) * generator.uniform();
}

void constant_(Tensor& tensor, float value) {
  std::fill_n(tensor.data(), tensor.numel(), value);
}

void zeros_(Tensor& tensor) {
  constant_(tensor, 0.0f);
}

void ones_(Tensor& tensor) {
  constant_(tensor, 1.0f);
}

}  // namespace nn_core::init
