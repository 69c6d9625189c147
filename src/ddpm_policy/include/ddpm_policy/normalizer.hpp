#pragma once
// Per-feature min-max normalisation to [-1, 1] (Diffusion Policy LinearNormalizer, mode "limits").
#include <string>

#include "ddpm_policy/matrix.hpp"
#include "nn_core/state_dict.hpp"

namespace ddpm_policy {

class MinMaxNormalizer {
 public:
  MinMaxNormalizer() = default;
  /// Fits on samples in rows: scale = 2 / (max - min), offset = -1 - scale * min per column;
  /// a column whose range is below 1e-4 gets scale 1 and offset -min (it maps to 0).
  static MinMaxNormalizer fit(const RowMatrix& samples);
  /// From saved parameters; `name` labels errors. Throws if the sizes differ, a scale is zero or
  /// a value is not finite.
  static MinMaxNormalizer from_parameters(const Eigen::RowVectorXf& scale,
                                          const Eigen::RowVectorXf& offset,
                                          const std::string& name);

  int dim() const { return static_cast<int>(scale_.size()); }
  const Eigen::RowVectorXf& scale() const { return scale_; }
  const Eigen::RowVectorXf& offset() const { return offset_; }

  /// x * scale + offset, row by row; x is (N, dim).
  RowMatrix normalize(const RowMatrix& x) const;
  /// (x - offset) / scale, row by row; x is (N, dim).
  RowMatrix unnormalize(const RowMatrix& x) const;

 private:
  void require_columns(const RowMatrix& x, const char* what) const;
  Eigen::RowVectorXf scale_;
  Eigen::RowVectorXf offset_;
};

/// The two normalisers a policy carries: observations and actions are fitted separately.
struct PolicyNormalizer {
  MinMaxNormalizer obs;
  MinMaxNormalizer action;
};

/// Stores `normalizer` in `tensors` as 1-d tensors "normalizer.{obs,action}.{scale,offset}", the
/// names every checkpoint of this package uses.
void put_normalizer_tensors(const PolicyNormalizer& normalizer, nn_core::StateDict& tensors);
/// Reads what put_normalizer_tensors stored, for the given feature counts. Throws
/// std::invalid_argument starting with `path` for a missing or mis-shaped tensor or invalid
/// parameters.
PolicyNormalizer read_normalizer_tensors(const nn_core::StateDict& tensors, int obs_dim,
                                         int action_dim, const std::string& path);

}  // namespace ddpm_policy
