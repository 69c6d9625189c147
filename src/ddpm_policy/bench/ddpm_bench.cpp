// ddpm_bench: the configurations and JSON fields of shared/anchors/torch_dit_bench.py, measured
// on ddpm_policy (one thread):
//   train_step_us        forward, backward and AdamW step for a batch of 64 windows
//   sample_ddpm_100_us   one action chunk (batch 1) with 100 DDPM passes
//   sample_ddim_10_us    one action chunk with 10 DDIM passes
// Prints one JSON object per configuration; `ddpm_bench cpu` or `ddpm_bench dp` runs one of them,
// and a second argument `thread-cpu-time` times with the thread's CPU clock instead of the wall
// clock (for a machine shared with other jobs).
#include <time.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "ddpm_policy/diffusion_transformer.hpp"
#include "ddpm_policy/random.hpp"
#include "ddpm_policy/sampler.hpp"
#include "ddpm_policy/training.hpp"

namespace {

using ddpm_policy::Config;
using ddpm_policy::RowMatrix;

struct BenchShape {
  int n_emb;
  int n_layer;
  int n_head;
  int horizon;
  int n_obs;
};

/// Wall-clock time, or this thread's CPU time (robust on a machine shared with other jobs).
struct Clock {
  bool thread_cpu = false;
  double seconds() const {
    if (thread_cpu) {
      timespec t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

/// Mean microseconds per call of `work` over `reps` calls, after `warmup` calls.
double time_us(const Clock& clock, int warmup, int reps, const std::function<void()>& work) {
  for (int i = 0; i < warmup; ++i) work();
  const double start = clock.seconds();
  for (int i = 0; i < reps; ++i) work();
  return (clock.seconds() - start) * 1e6 / reps;
}

void bench(const BenchShape& shape, int batch, const Clock& clock) {
  Config config;
  config.obs_dim = 25;  // torch_dit_bench.py: obs_dim 25, act_dim 7 (the Feeding task's sizes)
  config.action_dim = 7;
  config.n_emb = shape.n_emb;
  config.n_layer = shape.n_layer;
  config.n_head = shape.n_head;
  config.horizon = shape.horizon;
  config.obs_steps = shape.n_obs;
  config.p_drop_emb = 0.0f;  // the PyTorch script builds its model with p_drop = 0
  config.p_drop_attn = 0.0f;
  config.validate("ddpm_bench");

  nn_core::Generator generator(0);
  auto model = std::make_shared<ddpm_policy::DiffusionTransformer>(config, generator);
  int64_t params = 0;
  for (const nn_core::Tensor& p : model->parameters()) params += p.numel();
  nn_core::AdamWOptions adam;
  adam.lr = config.learning_rate;
  adam.beta1 = config.adam_beta1;
  adam.beta2 = config.adam_beta2;
  adam.weight_decay = config.weight_decay;
  nn_core::AdamW optimizer(model->optim_groups(config.weight_decay), adam);
  const ddpm_policy::NoiseSchedule schedule = ddpm_policy::NoiseSchedule::squaredcos_cap_v2(100);

  ddpm_policy::Rng rng(0);
  const RowMatrix obs = ddpm_policy::standard_normal(batch * config.obs_steps, config.obs_dim, rng);
  const RowMatrix actions =
      ddpm_policy::standard_normal(batch * config.horizon, config.action_dim, rng);
  model->train();
  const double train_us = time_us(clock, 3, 30, [&] {
    ddpm_policy::train_step(*model, optimizer, schedule, obs, actions, generator);
  });

  model->eval();
  ddpm_policy::TransformerNoisePredictor predictor(model);
  const RowMatrix cond = obs.topRows(config.obs_steps);
  ddpm_policy::SampleRequest request;
  request.horizon = config.horizon;
  request.action_dim = config.action_dim;
  request.kind = ddpm_policy::SamplerKind::kDdpm;
  const double ddpm_us =
      time_us(clock, 1, 5, [&] { ddpm_policy::sample(schedule, predictor, cond, request, rng); });
  request.kind = ddpm_policy::SamplerKind::kDdim;
  request.inference_steps = 10;
  const double ddim_us =
      time_us(clock, 1, 30, [&] { ddpm_policy::sample(schedule, predictor, cond, request, rng); });

  std::printf(
      "{\"bench\": \"dit\", \"n_emb\": %d, \"n_layer\": %d, \"n_head\": %d, \"horizon\": %d, "
      "\"n_obs\": %d, \"batch\": %d, \"params\": %lld, \"train_step_us\": %.1f, "
      "\"sample_ddpm_100_us\": %.1f, \"sample_ddim_10_us\": %.1f, \"impl\": \"ddpm_policy\", "
      "\"clock\": \"%s\"}\n",
      shape.n_emb, shape.n_layer, shape.n_head, shape.horizon, shape.n_obs, batch,
      static_cast<long long>(params), train_us, ddpm_us, ddim_us,
      clock.thread_cpu ? "thread_cpu" : "wall");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "all";
  const Clock clock{argc > 2 && std::string(argv[2]) == "thread-cpu-time"};
  if ((only != "all" && only != "cpu" && only != "dp") || (argc > 2 && !clock.thread_cpu) ||
      argc > 3) {
    std::fprintf(stderr, "error: usage: ddpm_bench [all|cpu|dp] [thread-cpu-time]\n");
    return 2;
  }
  if (only != "dp") bench({128, 4, 4, 16, 2}, 64, clock);   // CPU-sized
  if (only != "cpu") bench({256, 8, 4, 16, 2}, 64, clock);  // Diffusion Policy's low-dim size
  return 0;
}
