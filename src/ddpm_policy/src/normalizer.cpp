#include "ddpm_policy/normalizer.hpp"

#include <algorithm>
#include <stdexcept>

namespace ddpm_policy {

namespace {

nn_core::Tensor row_tensor(const Eigen::RowVectorXf& values) {
  return nn_core::Tensor::from_vector(
      nn_core::Shape({values.size()}),
      std::vector<float>(values.data(), values.data() + values.size()));
}

Eigen::RowVectorXf row_vector(const nn_core::StateDict& tensors, const std::string& name,
                              int expected_size, const std::string& path) {
  const auto found = tensors.find(name);
  if (found == tensors.end()) throw std::invalid_argument(path + ": missing tensor " + name);
  const nn_core::Tensor& tensor = found->second;
  if (tensor.dim() != 1 || tensor.numel() != expected_size) {
    throw std::invalid_argument(path + ": tensor " + name + " must have shape [" +
                                std::to_string(expected_size) + "] (got " + tensor.shape().str() +
                                ")");
  }
  return Eigen::Map<const Eigen::RowVectorXf>(tensor.data(), expected_size);
}

MinMaxNormalizer read_normalizer(const nn_core::StateDict& tensors, const std::string& which,
                                 int dim, const std::string& path) {
  const std::string prefix = "normalizer." + which + ".";
  return MinMaxNormalizer::from_parameters(row_vector(tensors, prefix + "scale", dim, path),
                                           row_vector(tensors, prefix + "offset", dim, path),
                                           path + ": " + prefix + "{scale,offset}");
}

}  // namespace

MinMaxNormalizer MinMaxNormalizer::fit(const RowMatrix& samples) {
  if (samples.rows() == 0 || samples.cols() == 0) {
    throw std::invalid_argument(
        "MinMaxNormalizer::fit: need at least one sample of at least one "
        "feature (got (" +
        std::to_string(samples.rows()) + ", " + std::to_string(samples.cols()) + "))");
  }
  if (!samples.allFinite()) {
    throw std::invalid_argument("MinMaxNormalizer::fit: samples contain NaN or infinity");
  }
  constexpr float kMinRange = 1e-4f;  // Diffusion Policy range_eps
  // Scalar extrema: GCC 12 warns falsely inside Eigen's AVX-512 min/max packets.
  Eigen::RowVectorXf low = samples.row(0);
  Eigen::RowVectorXf high = samples.row(0);
  for (Eigen::Index i = 1; i < samples.rows(); ++i) {
    for (Eigen::Index j = 0; j < samples.cols(); ++j) {
      low[j] = std::min(low[j], samples(i, j));
      high[j] = std::max(high[j], samples(i, j));
    }
  }
  MinMaxNormalizer normalizer;
  normalizer.scale_.resize(samples.cols());
  normalizer.offset_.resize(samples.cols());
  for (Eigen::Index j = 0; j < samples.cols(); ++j) {
    const float range = high[j] - low[j];
    if (range < kMinRange) {
      normalizer.scale_[j] = 1.0f;
      normalizer.offset_[j] = -low[j];
    } else {
      normalizer.scale_[j] = 2.0f / range;
      normalizer.offset_[j] = -1.0f - normalizer.scale_[j] * low[j];
    }
  }
  return normalizer;
}

MinMaxNormalizer MinMaxNormalizer::from_parameters(const Eigen::RowVectorXf& scale,
                                                   const Eigen::RowVectorXf& offset,
                                                   const std::string& name) {
  if (scale.size() == 0 || scale.size() != offset.size()) {
    throw std::invalid_argument(name + ": scale has " + std::to_string(scale.size()) +
                                " entries and offset " + std::to_string(offset.size()) +
                                "; expected the same positive count");
  }
  if (!scale.allFinite() || !offset.allFinite() || (scale.array() == 0.0f).any()) {
    throw std::invalid_argument(name + ": scale and offset must be finite and scale nonzero");
  }
  MinMaxNormalizer normalizer;
  normalizer.scale_ = scale;
  normalizer.offset_ = offset;
  return normalizer;
}

void MinMaxNormalizer::require_columns(const RowMatrix& x, const char* what) const {
  if (x.cols() != scale_.size()) {
    throw std::invalid_argument(std::string("MinMaxNormalizer::") + what + ": expected " +
                                std::to_string(scale_.size()) + " features per row, got " +
                                std::to_string(x.cols()));
  }
}

RowMatrix MinMaxNormalizer::normalize(const RowMatrix& x) const {
  require_columns(x, "normalize");
  return (x.array().rowwise() * scale_.array()).rowwise() + offset_.array();
}

RowMatrix MinMaxNormalizer::unnormalize(const RowMatrix& x) const {
  require_columns(x, "unnormalize");
  return (x.array().rowwise() - offset_.array()).rowwise() / scale_.array();
}

void put_normalizer_tensors(const PolicyNormalizer& normalizer, nn_core::StateDict& tensors) {
  tensors["normalizer.obs.scale"] = row_tensor(normalizer.obs.scale());
  tensors["normalizer.obs.offset"] = row_tensor(normalizer.obs.offset());
  tensors["normalizer.action.scale"] = row_tensor(normalizer.action.scale());
  tensors["normalizer.action.offset"] = row_tensor(normalizer.action.offset());
}

PolicyNormalizer read_normalizer_tensors(const nn_core::StateDict& tensors, int obs_dim,
                                         int action_dim, const std::string& path) {
  return {read_normalizer(tensors, "obs", obs_dim, path),
          read_normalizer(tensors, "action", action_dim, path)};
}

}  // namespace ddpm_policy
