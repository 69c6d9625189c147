#include <gtest/gtest.h>

#include <cmath>
#include <nn_core/linear.hpp>

#include "ppo/actor_critic.hpp"

namespace {

ppo::ActorCriticOptions small_options() {
  ppo::ActorCriticOptions options;
  options.obs_dim = 3;
  options.act_dim = 2;
  options.actor_hidden = {16, 8};
  options.critic_hidden = {12};
  options.log_std_init = -0.5;
  return options;
}

// Largest |(W^T W)_ij - gain^2 delta_ij| for a weight with more rows than columns, or of W W^T.
double orthogonality_error(const nn_core::Tensor& weight, double gain) {
  const std::int64_t rows = weight.size(0), cols = weight.size(1);
  const bool by_columns = rows >= cols;
  const std::int64_t n = by_columns ? cols : rows;
  double worst = 0.0;
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = 0; j < n; ++j) {
      double dot = 0.0;
      for (std::int64_t k = 0; k < (by_columns ? rows : cols); ++k)
        dot += by_columns ? weight.data()[k * cols + i] * weight.data()[k * cols + j]
                          : weight.data()[i * cols + k] * weight.data()[j * cols + k];
      worst = std::max(worst, std::abs(dot - (i == j ? gain * gain : 0.0)));
    }
  return worst;
}

}  // namespace

TEST(ActorCritic, NamesParametersLikeAPyTorchModule) {
  ppo::ActorCritic net(small_options(), 1);
  std::vector<std::string> names;
  for (const auto& [name, tensor] : net.named_parameters()) names.push_back(name);
  // A module's own parameters come before its children's, as in torch.nn.Module.
  EXPECT_EQ(names, (std::vector<std::string>{"log_std", "actor.0.weight", "actor.0.bias",
                                             "actor.2.weight", "actor.2.bias", "actor.4.weight",
                                             "actor.4.bias", "critic.0.weight", "critic.0.bias",
                                             "critic.2.weight", "critic.2.bias"}));
}

TEST(ActorCritic, InitialisesOrthogonallyWithCleanRlGains) {
  ppo::ActorCritic net(small_options(), 3);
  const auto state = net.state_dict();
  EXPECT_LT(orthogonality_error(state.at("actor.0.weight"), std::sqrt(2.0)), 1e-5);
  EXPECT_LT(orthogonality_error(state.at("actor.2.weight"), std::sqrt(2.0)), 1e-5);
  EXPECT_LT(orthogonality_error(state.at("actor.4.weight"), 0.01), 1e-7);
  EXPECT_LT(orthogonality_error(state.at("critic.0.weight"), std::sqrt(2.0)), 1e-5);
  EXPECT_LT(orthogonality_error(state.at("critic.2.weight"), 1.0), 1e-5);
  for (const auto& [name, tensor] : state) {
    if (name.find("bias") == std::string::npos) continue;
    for (float b : tensor.to_vector()) ASSERT_EQ(b, 0.0f) << name;
  }
  for (float s : state.at("log_std").to_vector()) EXPECT_FLOAT_EQ(s, -0.5f);
}

TEST(ActorCritic, OutputsHaveTheDocumentedShapesAndSeedFixesTheWeights) {
  ppo::ActorCritic a(small_options(), 7), b(small_options(), 7), c(small_options(), 8);
  const auto obs =
      nn_core::Tensor::from_vector(nn_core::Shape({5, 3}), std::vector<float>(15, 0.3f));
  EXPECT_EQ(a.action_mean(obs).shape().str(), nn_core::Shape({5, 2}).str());
  EXPECT_EQ(a.value(obs).shape().str(), nn_core::Shape({5, 1}).str());
  EXPECT_EQ(a.value(obs).to_vector(), b.value(obs).to_vector());
  EXPECT_NE(a.value(obs).to_vector(), c.value(obs).to_vector());
}
