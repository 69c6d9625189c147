#pragma once
// Separate actor and critic MLPs and a state-independent log-std, initialised as CleanRL and SB3
// do: orthogonal weights with gain sqrt(2) in hidden layers, 0.01 in the mean head, 1 in the
// value head, zero biases, log-std at log_std_init. The policy is
// nn_core::DiagGaussian(action_mean(obs), log_std()).
#include <cstdint>
#include <memory>
#include <nn_core/module.hpp>
#include <nn_core/sequential.hpp>
#include <nn_core/tensor.hpp>
#include <vector>

#include "ppo/config.hpp"

namespace ppo {

struct ActorCriticOptions {
  std::int64_t obs_dim = 0;
  std::int64_t act_dim = 0;
  std::vector<std::int64_t> actor_hidden = {64, 64};
  std::vector<std::int64_t> critic_hidden = {64, 64};
  Activation activation = Activation::kRelu;
  double log_std_init = 0.0;

  /// The network part of a Config, for the given env sizes.
  static ActorCriticOptions from_config(const Config& config, std::int64_t obs_dim,
                                        std::int64_t act_dim);
};

/// Parameters are named "actor.<i>.weight", "critic.<i>.bias" and "log_std", as a PyTorch module
/// with attributes actor, critic (nn.Sequential) and log_std would name them.
class ActorCritic : public nn_core::Module {
 public:
  ActorCritic(const ActorCriticOptions& options, std::uint64_t seed);

  const ActorCriticOptions& options() const { return options_; }
  /// (B, obs_dim) normalised observations -> (B, act_dim) mean action.
  nn_core::Tensor action_mean(const nn_core::Tensor& observations) {
    return (*actor_)(observations);
  }
  /// (B, obs_dim) -> (B, 1) state value.
  nn_core::Tensor value(const nn_core::Tensor& observations) { return (*critic_)(observations); }
  /// (act_dim) state-independent log standard deviation of the Gaussian policy.
  const nn_core::Tensor& log_std() const { return log_std_; }

 private:
  ActorCriticOptions options_;
  std::shared_ptr<nn_core::Sequential> actor_;
  std::shared_ptr<nn_core::Sequential> critic_;
  nn_core::Tensor log_std_;
};

}  // namespace ppo
