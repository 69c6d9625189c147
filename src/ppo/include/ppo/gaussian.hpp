#pragma once
// The diagonal Gaussian policy distribution N(mean, exp(log_std)^2), log-probabilities and
// entropy summed over action dimensions (torch.distributions.Normal(...).log_prob(a).sum(1)).
#include <nn_core/tensor.hpp>

namespace ppo {

/// (B, A) actions, (B, A) means, (1, A) log-std -> (B) log-probabilities; differentiable.
nn_core::Tensor gaussian_log_prob(const nn_core::Tensor& actions, const nn_core::Tensor& mean,
                                  const nn_core::Tensor& log_std);

/// Entropy of the state-independent distribution, the same for every row: a scalar.
nn_core::Tensor gaussian_entropy(const nn_core::Tensor& log_std);

/// Log-probability of a = mean + exp(log_std) * noise, from the noise (no tensors).
double gaussian_log_prob_of_noise(const float* noise, const float* log_std, std::size_t act_dim);

}  // namespace ppo
