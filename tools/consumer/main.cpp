// Links nn_core and ppo from their install space and uses each: an nn_core MLP fits one step of
// a regression with Adam, and ppo's bundled Pendulum-v1 runs an episode with that MLP as policy.
#include <cmath>
#include <cstdio>
#include <vector>

#include <nn_core/nn_core.hpp>
#include <ppo/ppo.hpp>

int main() {
  nn_core::Generator gen(7);
  auto mlp = nn_core::make_mlp({3, {16}, 1, nn_core::Activation::kTanh}, gen);
  nn_core::Adam optimizer(mlp->parameters(), {1e-2, 0.9, 0.999, 1e-8});
  const nn_core::Tensor x = nn_core::Tensor::from_vector({2, 3}, {0.1f, 0.2f, 0.3f, -0.3f, 0.2f, 0.1f});
  const nn_core::Tensor target = nn_core::Tensor::from_vector({2, 1}, {1.0f, -1.0f});
  const auto loss_of = [&] { return nn_core::mse_loss(mlp->forward(x), target); };
  const float before = loss_of().item();
  for (int i = 0; i < 50; ++i) {
    optimizer.zero_grad();
    nn_core::Tensor loss = loss_of();
    loss.backward();
    optimizer.step();
  }
  const float after = loss_of().item();

  auto env = ppo::bundled_env_factory("pendulum")();
  std::vector<float> observation;
  env->reset(1, observation);
  ppo::StepResult result;
  double episode_return = 0.0;
  do {
    nn_core::NoGradGuard no_grad;
    const float torque = mlp->forward(nn_core::Tensor::from_vector({1, 3}, observation)).item();
    env->step({2.0f * torque}, result);
    episode_return += result.reward;
    observation = result.observation;
  } while (!result.terminated && !result.truncated);

  std::printf("consumer: nn_core loss %.4f -> %.4f, ppo pendulum return %.1f\n", before, after,
              episode_return);
  return (after < before && std::isfinite(episode_return)) ? 0 : 1;
}
