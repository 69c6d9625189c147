#include "ppo/ppo_loss.hpp"

#include <cmath>
#include <nn_core/arithmetic.hpp>
#include <nn_core/autograd.hpp>
#include <nn_core/elementwise.hpp>
#include <nn_core/reduction.hpp>
#include <stdexcept>
#include <string>

namespace ppo {
namespace {

nn_core::Tensor constant(const std::vector<float>& values) {
  return nn_core::Tensor::from_vector(nn_core::Shape({static_cast<std::int64_t>(values.size())}),
                                      values);
}

}  // namespace

void normalize_advantages(std::vector<float>& advantages) {
  const std::size_t n = advantages.size();
  if (n < 2)
    throw std::invalid_argument("normalize_advantages: needs at least 2 values (got " +
                                std::to_string(n) + ")");
  double mean = 0.0;
  for (float a : advantages) mean += a;
  mean /= static_cast<double>(n);
  double sum_sq = 0.0;
  for (float a : advantages) sum_sq += (a - mean) * (a - mean);
  const double inv = 1.0 / (std::sqrt(sum_sq / static_cast<double>(n - 1)) + 1e-8);
  for (float& a : advantages) a = static_cast<float>((a - mean) * inv);
}

PpoLoss ppo_loss(const nn_core::Tensor& new_log_probs, const nn_core::Tensor& new_values,
                 const nn_core::Tensor& entropy, const MinibatchTargets& targets,
                 const PpoLossOptions& options) {
  const std::int64_t batch = new_log_probs.numel();
  if (new_log_probs.dim() != 1 || new_values.dim() != 1)
    throw std::invalid_argument("ppo_loss: new_log_probs and new_values must be (B), got " +
                                new_log_probs.shape().str() + " and " + new_values.shape().str());
  if (new_values.numel() != batch ||
      static_cast<std::int64_t>(targets.old_log_probs.size()) != batch ||
      static_cast<std::int64_t>(targets.advantages.size()) != batch ||
      static_cast<std::int64_t>(targets.returns.size()) != batch ||
      static_cast<std::int64_t>(targets.old_values.size()) != batch)
    throw std::invalid_argument("ppo_loss: every input needs " + std::to_string(batch) +
                                " values (new_values " + std::to_string(new_values.numel()) +
                                ", old_log_probs " + std::to_string(targets.old_log_probs.size()) +
                                ", advantages " + std::to_string(targets.advantages.size()) +
                                ", returns " + std::to_string(targets.returns.size()) +
                                ", old_values " + std::to_string(targets.old_values.size()) + ")");
  const auto clip = static_cast<float>(options.clip_coef);
  PpoLoss result;

  const nn_core::Tensor log_ratio = new_log_probs - constant(targets.old_log_probs);
  const nn_core::Tensor ratio = nn_core::exp(log_ratio);
  {
    const float* r = ratio.data();
    const float* lr = log_ratio.data();
    double kl = 0.0, clipped = 0.0;
    for (std::int64_t i = 0; i < batch; ++i) {
      kl += (r[i] - 1.0) - lr[i];
      clipped += std::abs(r[i] - 1.0f) > clip ? 1.0 : 0.0;
    }
    result.approx_kl = kl / static_cast<double>(batch);
    result.clip_fraction = clipped / static_cast<double>(batch);
  }

  std::vector<float> advantages = targets.advantages;
  if (options.norm_adv) normalize_advantages(advantages);
  const nn_core::Tensor negative_advantages = constant(advantages) * -1.0f;
  const nn_core::Tensor pg_loss = nn_core::mean(
      nn_core::maximum(negative_advantages * ratio,
                       negative_advantages * nn_core::clamp(ratio, 1 - clip, 1 + clip)));

  const nn_core::Tensor& values = new_values;
  const nn_core::Tensor returns = constant(targets.returns);
  const nn_core::Tensor unclipped = nn_core::square(values - returns);
  nn_core::Tensor v_loss;
  if (options.clip_vloss) {
    const nn_core::Tensor old_values = constant(targets.old_values);
    const nn_core::Tensor v_clipped = old_values + nn_core::clamp(values - old_values, -clip, clip);
    v_loss =
        0.5f * nn_core::mean(nn_core::maximum(unclipped, nn_core::square(v_clipped - returns)));
  } else {
    v_loss = 0.5f * nn_core::mean(unclipped);
  }
  const nn_core::Tensor entropy_loss = nn_core::mean(entropy);

  result.total = pg_loss - static_cast<float>(options.ent_coef) * entropy_loss +
                 static_cast<float>(options.vf_coef) * v_loss;
  result.policy_loss = pg_loss.item();
  result.value_loss = v_loss.item();
  result.entropy = entropy_loss.item();
  return result;
}

}  // namespace ppo
