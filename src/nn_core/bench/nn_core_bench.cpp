// Timings of the PPO actor-critic update and of single-observation policy inference, with the
// shapes, loss and JSON fields of shared/anchors/torch_mlp_bench.py, so the two print comparable
// lines. One thread. Usage: nn_core_bench [--iters-scale F]  (F scales every iteration count).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "nn_core/nn_core.hpp"

namespace {

using nn_core::Shape;
using nn_core::Tensor;

double now_us() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string hidden_json(const std::vector<int64_t>& hidden) {
  std::string s = "[";
  for (size_t i = 0; i < hidden.size(); ++i) s += (i ? ", " : "") + std::to_string(hidden[i]);
  return s + "]";
}

std::shared_ptr<nn_core::Sequential> mlp(int64_t in, const std::vector<int64_t>& hidden,
                                         int64_t out, nn_core::Generator& generator) {
  return nn_core::make_mlp({in, hidden, out, nn_core::Activation::kReLU}, generator);
}

double bench_ppo(int64_t obs_dim, int64_t act_dim, const std::vector<int64_t>& hidden,
                 int64_t batch, int iters) {
  nn_core::Generator generator(0);
  auto actor = mlp(obs_dim, hidden, act_dim, generator);
  auto critic = mlp(obs_dim, hidden, 1, generator);
  Tensor log_std = Tensor::zeros(Shape{act_dim}).set_requires_grad(true);
  std::vector<Tensor> params = actor->parameters();
  for (const Tensor& p : critic->parameters()) params.push_back(p);
  params.push_back(log_std);
  nn_core::Adam opt(params, {3e-4, 0.9, 0.999, 1e-5});
  const Tensor obs = Tensor::randn(Shape{batch, obs_dim}, generator);
  const Tensor act = Tensor::randn(Shape{batch, act_dim}, generator);
  const Tensor old_logp = Tensor::randn(Shape{batch}, generator);
  const Tensor adv = Tensor::randn(Shape{batch}, generator);
  const Tensor ret = Tensor::randn(Shape{batch}, generator);

  auto step = [&] {
    const Tensor mean = actor->forward(obs);
    const nn_core::DiagGaussian dist(mean, log_std);
    const Tensor logp = dist.log_prob(act);
    const Tensor ratio = nn_core::exp(logp - old_logp);
    const Tensor pg =
        -nn_core::mean(nn_core::minimum(ratio * adv, nn_core::clamp(ratio, 0.8f, 1.2f) * adv));
    const Tensor v = nn_core::squeeze(critic->forward(obs), -1);
    const Tensor loss =
        pg + 0.5f * nn_core::mean(nn_core::square(v - ret)) - 0.0f * nn_core::mean(dist.entropy());
    opt.zero_grad();
    loss.backward();
    nn_core::clip_grad_norm_(params, 0.5);
    opt.step();
  };
  for (int i = 0; i < 20; ++i) step();
  const double t0 = now_us();
  for (int i = 0; i < iters; ++i) step();
  return (now_us() - t0) / iters;
}

double bench_act(int64_t obs_dim, int64_t act_dim, const std::vector<int64_t>& hidden, int iters) {
  nn_core::Generator generator(0);
  auto actor = mlp(obs_dim, hidden, act_dim, generator);
  const Tensor obs = Tensor::randn(Shape{1, obs_dim}, generator);
  nn_core::NoGradGuard no_grad;
  float sink = 0.0f;
  for (int i = 0; i < 100; ++i) sink += actor->forward(obs).data()[0];
  const double t0 = now_us();
  for (int i = 0; i < iters; ++i) sink += actor->forward(obs).data()[0];
  const double us = (now_us() - t0) / iters;
  if (std::isnan(sink)) std::fprintf(stderr, "nan\n");
  return us;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    double scale = 1.0;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--iters-scale") == 0 && i + 1 < argc) {
        scale = std::stod(argv[++i]);
        if (!(scale > 0.0)) throw std::invalid_argument("--iters-scale must be > 0");
      } else {
        throw std::invalid_argument(std::string("unknown argument '") + argv[i] +
                                    "' (usage: nn_core_bench [--iters-scale F])");
      }
    }
    const int64_t obs_dim = 25, act_dim = 7;  // feeding task with a 7-DOF arm, as the anchor
    for (const std::vector<int64_t>& hidden : {std::vector<int64_t>{64, 64}, {256, 256}}) {
      for (int64_t batch : {64, 512}) {
        const double us = bench_ppo(obs_dim, act_dim, hidden, batch, int(300 * scale) + 1);
        std::printf(
            "{\"bench\": \"ppo_update\", \"obs\": %lld, \"act\": %lld, \"hidden\": %s, "
            "\"batch\": %lld, \"us_per_step\": %.1f, \"impl\": \"nn_core\"}\n",
            (long long)obs_dim, (long long)act_dim, hidden_json(hidden).c_str(), (long long)batch,
            us);
        std::fflush(stdout);
      }
      const double us = bench_act(obs_dim, act_dim, hidden, int(3000 * scale) + 1);
      std::printf(
          "{\"bench\": \"policy_act\", \"obs\": %lld, \"act\": %lld, \"hidden\": %s, "
          "\"batch\": 1, \"us_per_step\": %.2f, \"impl\": \"nn_core\"}\n",
          (long long)obs_dim, (long long)act_dim, hidden_json(hidden).c_str(), us);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
