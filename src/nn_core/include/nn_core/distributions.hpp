#pragma once
// The diagonal Gaussian policy distribution of PPO (torch.distributions.Normal, summed over the
// action dimension as CleanRL does).

#include "nn_core/generator.hpp"
#include "nn_core/tensor.hpp"

namespace nn_core {

/// Independent normals per action dimension. `mean` is (batch, act); `log_std` is (act) (a
/// state-independent parameter, broadcast over the batch) or (batch, act).
class DiagGaussian {
 public:
  /// Throws std::invalid_argument if the shapes do not fit.
  DiagGaussian(Tensor mean, Tensor log_std);

  /// Sum over the last axis of log N(value; mean, exp(log_std)^2): shape (batch). Differentiable
  /// in mean, log_std and value; one fused op.
  Tensor log_prob(const Tensor& value) const;
  /// Sum over the last axis of 0.5 + 0.5 log(2 pi) + log_std: shape (batch).
  Tensor entropy() const;
  /// mean + exp(log_std) * N(0, 1), without gradient: shape (batch, act).
  Tensor sample(Generator& generator) const;

  const Tensor& mean() const { return mean_; }
  const Tensor& log_std() const { return log_std_; }

 private:
  Tensor mean_;
  Tensor log_std_;
};

}  // namespace nn_core
