#include "ppo/gaussian.hpp"

#include <cmath>
#include <nn_core/arithmetic.hpp>
#include <nn_core/elementwise.hpp>
#include <nn_core/reduction.hpp>

namespace ppo {
namespace {
const double kHalfLogTwoPi = 0.5 * std::log(2.0 * M_PI);
}

nn_core::Tensor gaussian_log_prob(const nn_core::Tensor& actions, const nn_core::Tensor& mean,
                                  const nn_core::Tensor& log_std) {
  const auto act_dim = static_cast<float>(log_std.numel());
  const nn_core::Tensor z = (actions - mean) * nn_core::exp(-log_std);
  const nn_core::Tensor quadratic = nn_core::sum(nn_core::square(z), 1);
  return nn_core::affine(quadratic, -0.5f, static_cast<float>(-act_dim * kHalfLogTwoPi)) -
         nn_core::sum(log_std);
}

nn_core::Tensor gaussian_entropy(const nn_core::Tensor& log_std) {
  const auto act_dim = static_cast<float>(log_std.numel());
  return nn_core::sum(log_std) + static_cast<float>(act_dim * (0.5 + kHalfLogTwoPi));
}

double gaussian_log_prob_of_noise(const float* noise, const float* log_std, std::size_t act_dim) {
  double total = 0.0;
  for (std::size_t i = 0; i < act_dim; ++i)
    total += -0.5 * double(noise[i]) * noise[i] - log_std[i] - kHalfLogTwoPi;
  return total;
}

}  // namespace ppo
