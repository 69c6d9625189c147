#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ppo/ppo_loss.hpp"

namespace {

nn_core::Tensor vector_tensor(std::vector<float> values) {
  return nn_core::Tensor::from_vector(nn_core::Shape({static_cast<std::int64_t>(values.size())}),
                                      values);
}

// Four samples: ratios 1, e^0.5 (clipped above), e^-0.5 (clipped below), e^0.1 (inside).
struct Fixture {
  std::vector<float> new_log_probs = {0.0f, 0.5f, -0.5f, 0.1f};
  std::vector<float> new_values = {1.0f, 2.0f, 3.0f, 0.0f};
  ppo::MinibatchTargets targets{{0.0f, 0.0f, 0.0f, 0.0f},
                                {1.0f, 2.0f, -1.0f, -2.0f},
                                {1.5f, 2.0f, 2.0f, -1.0f},
                                {0.9f, 2.5f, 3.0f, 0.5f}};
  ppo::PpoLossOptions options{0.2, true, 0.01, 0.5, false};
  float entropy = 1.3f;

  ppo::PpoLoss loss(nn_core::Tensor* log_probs = nullptr) const {
    const nn_core::Tensor lp = log_probs ? *log_probs : vector_tensor(new_log_probs);
    return ppo::ppo_loss(lp, vector_tensor(new_values), nn_core::Tensor::scalar(entropy), targets,
                         options);
  }
};

}  // namespace

TEST(PpoLoss, TermsMatchHandComputation) {
  const Fixture f;
  const ppo::PpoLoss loss = f.loss();
  const double r1 = std::exp(0.5), r2 = std::exp(-0.5), r3 = std::exp(0.1);
  // max(-A r, -A clamp(r, 0.8, 1.2)) per sample
  const double pg = (std::max(-1.0, -1.0) + std::max(-2.0 * r1, -2.0 * 1.2) +
                     std::max(1.0 * r2, 1.0 * 0.8) + std::max(2.0 * r3, 2.0 * r3)) /
                    4.0;
  EXPECT_NEAR(loss.policy_loss, pg, 1e-6);
  // (V - R)^2 = .25, 0, 1, 1; clipped V = 1.0, 2.3, 3.0, 0.3 -> .25, .09, 1, 1.69
  const double v = 0.5 * (0.25 + 0.09 + 1.0 + 1.69) / 4.0;
  EXPECT_NEAR(loss.value_loss, v, 1e-6);
  EXPECT_NEAR(loss.entropy, 1.3, 1e-6);
  EXPECT_NEAR(loss.total.item(), pg - 0.01 * 1.3 + 0.5 * v, 1e-6);
  const double kl = ((r1 - 1 - 0.5) + (r2 - 1 + 0.5) + (r3 - 1 - 0.1)) / 4.0;
  EXPECT_NEAR(loss.approx_kl, kl, 1e-6);
  EXPECT_DOUBLE_EQ(loss.clip_fraction, 0.5);
}

TEST(PpoLoss, UnclippedValueLossIsHalfTheMse) {
  Fixture f;
  f.options.clip_vloss = false;
  EXPECT_NEAR(f.loss().value_loss, 0.5 * (0.25 + 0.0 + 1.0 + 1.0) / 4.0, 1e-6);
}

TEST(PpoLoss, NormalisedAdvantagesUseTheUnbiasedStd) {
  std::vector<float> a = {1.0f, 2.0f, -1.0f, -2.0f};
  ppo::normalize_advantages(a);
  const double std = std::sqrt((1.0 + 4.0 + 1.0 + 4.0) / 3.0);
  EXPECT_NEAR(a[0], 1.0 / (std + 1e-8), 1e-6);
  EXPECT_NEAR(a[3], -2.0 / (std + 1e-8), 1e-6);
  Fixture f;
  f.options.norm_adv = true;
  const ppo::PpoLoss loss = f.loss();
  // Sample 0 has ratio 1: its term is -A_n; samples 1..3 as above with normalised advantages.
  const double r1 = std::exp(0.5), r2 = std::exp(-0.5), r3 = std::exp(0.1);
  const double pg =
      (-a[0] + std::max(-a[1] * r1, -a[1] * 1.2) + std::max(-a[2] * r2, -a[2] * 0.8) + -a[3] * r3) /
      4.0;
  EXPECT_NEAR(loss.policy_loss, pg, 1e-6);
}

TEST(PpoLoss, PolicyGradientMatchesCentralDifferences) {
  const Fixture f;
  nn_core::Tensor log_probs = vector_tensor(f.new_log_probs);
  log_probs.set_requires_grad();
  f.loss(&log_probs).total.backward();
  const std::vector<float> grad = log_probs.grad().to_vector();
  // Clipped samples (1, 2) get no policy gradient; the others get -A * ratio / 4.
  EXPECT_NEAR(grad[1], 0.0, 1e-7);
  EXPECT_NEAR(grad[2], 0.0, 1e-7);
  for (int i : {0, 3}) {
    nn_core::Tensor probe = vector_tensor(f.new_log_probs);
    const float h = 1e-3f;
    probe.data()[i] += h;
    const double up = f.loss(&probe).total.item();
    probe.data()[i] -= 2 * h;
    const double down = f.loss(&probe).total.item();
    EXPECT_NEAR(grad[i], (up - down) / (2 * h), 1e-3) << "sample " << i;
  }
}

TEST(PpoLoss, RejectsMismatchedSizes) {
  Fixture f;
  f.targets.returns.pop_back();
  EXPECT_THAT([&] { f.loss(); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("returns 3")));
}
