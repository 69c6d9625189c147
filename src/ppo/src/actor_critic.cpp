#include "ppo/actor_critic.hpp"

#include <cmath>
#include <nn_core/generator.hpp>
#include <nn_core/init.hpp>
#include <nn_core/linear.hpp>

namespace ppo {
namespace {

std::shared_ptr<nn_core::Sequential> make_network(std::int64_t in, std::int64_t out,
                                                  const std::vector<std::int64_t>& hidden,
                                                  Activation activation, float head_gain,
                                                  nn_core::Generator& generator) {
  nn_core::MlpOptions options;
  options.in_features = in;
  options.hidden = hidden;
  options.out_features = out;
  options.activation =
      activation == Activation::kRelu ? nn_core::Activation::kReLU : nn_core::Activation::kTanh;
  auto network = nn_core::make_mlp(options, generator);
  for (std::size_t i = 0; i < network->size(); i += 2) {  // Linear layers at even indices
    auto& layer = dynamic_cast<nn_core::Linear&>(*(*network)[i]);
    const bool head = i + 1 == network->size();
    nn_core::init::orthogonal_(layer.weight, head ? head_gain : std::sqrt(2.0f), generator);
    nn_core::init::zeros_(layer.bias);
  }
  return network;
}

}  // namespace

ActorCriticOptions ActorCriticOptions::from_config(const Config& config, std::int64_t obs_dim,
                                                   std::int64_t act_dim) {
  ActorCriticOptions options;
  options.obs_dim = obs_dim;
  options.act_dim = act_dim;
  options.actor_hidden = config.actor_hidden;
  options.critic_hidden = config.critic_hidden;
  options.activation = config.activation;
  options.log_std_init = config.log_std_init;
  return options;
}

ActorCritic::ActorCritic(const ActorCriticOptions& options, std::uint64_t seed)
    : options_(options) {
  nn_core::Generator generator(seed);
  actor_ =
      register_module("actor", make_network(options.obs_dim, options.act_dim, options.actor_hidden,
                                            options.activation, 0.01f, generator));
  critic_ = register_module("critic", make_network(options.obs_dim, 1, options.critic_hidden,
                                                   options.activation, 1.0f, generator));
  log_std_ = register_parameter("log_std",
                                nn_core::Tensor::full(nn_core::Shape({options.act_dim}),
                                                      static_cast<float>(options.log_std_init)));
}

}  // namespace ppo
