#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ddpm_policy/diffusion_planner.hpp"

namespace ddpm_policy {
namespace {

/// The exact predictor for data concentrated at one normalised point; records its conditions.
class PointMassOracle : public NoisePredictor {
 public:
  PointMassOracle(const NoiseSchedule& schedule, float target)
      : schedule_(schedule), target_(target) {}
  RowMatrix predict_noise(const RowMatrix& noisy, int t, const RowMatrix& cond) override {
    conditions.push_back(cond);
    const auto a = static_cast<float>(std::sqrt(schedule_.alpha_bar(t)));
    const auto b = static_cast<float>(std::sqrt(1.0 - schedule_.alpha_bar(t)));
    return (noisy.array() - a * target_) / b;
  }
  std::vector<RowMatrix> conditions;

 private:
  const NoiseSchedule& schedule_;
  float target_;
};

Config planner_config() {
  Config config;
  config.obs_dim = 2;
  config.action_dim = 1;
  config.sampler = SamplerKind::kDdim;
  config.inference_steps = 5;
  return config;
}

PolicyNormalizer planner_normalizer() {
  RowMatrix obs(2, 2);
  obs << 0.0f, -4.0f, 10.0f, 4.0f;
  RowMatrix actions(2, 1);
  actions << 0.0f, 10.0f;
  return {MinMaxNormalizer::fit(obs), MinMaxNormalizer::fit(actions)};
}

TEST(DiffusionPlanner, NormalisesTheHistoryAndUnnormalisesThePlan) {
  const Config config = planner_config();
  const NoiseSchedule schedule = NoiseSchedule::from_config(config);
  auto oracle = std::make_shared<PointMassOracle>(schedule, 0.5f);
  DiffusionPlanner planner(config, planner_normalizer(), oracle);
  RowMatrix history(2, 2);
  history << 5.0f, 0.0f, 10.0f, -4.0f;
  Rng rng(3);
  const RowMatrix plan = planner.plan(history, rng);
  ASSERT_EQ(plan.rows(), 16);
  ASSERT_EQ(plan.cols(), 1);
  EXPECT_LT((plan.array() - 7.5f).abs().maxCoeff(), 1e-3f);  // normalised 0.5 of [0, 10]
  ASSERT_EQ(oracle->conditions.size(), 5u);
  RowMatrix expected_cond(2, 2);
  expected_cond << 0.0f, 0.0f, 1.0f, -1.0f;
  EXPECT_TRUE(oracle->conditions.front().isApprox(expected_cond));
}

TEST(DiffusionPlanner, DrivesTheRecedingHorizonExecutor) {
  const Config config = planner_config();
  const NoiseSchedule schedule = NoiseSchedule::from_config(config);
  auto planner = std::make_shared<DiffusionPlanner>(
      config, planner_normalizer(), std::make_shared<PointMassOracle>(schedule, -1.0f));
  RecedingHorizonExecutor executor(planner,
                                   {config.obs_steps, config.horizon, config.action_steps});
  executor.reset(0);
  for (int step = 0; step < 10; ++step) {
    EXPECT_NEAR(executor.act(Eigen::Vector2f(1.0f, 2.0f))[0], 0.0f, 1e-3f);
  }
  EXPECT_EQ(executor.plans(), 2);
}

TEST(DiffusionPlanner, RejectsMismatchedNormalisersAndHistories) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  Config config = planner_config();
  const NoiseSchedule schedule = NoiseSchedule::from_config(config);
  auto oracle = std::make_shared<PointMassOracle>(schedule, 0.0f);
  config.obs_dim = 3;
  EXPECT_THAT([&] { DiffusionPlanner(config, planner_normalizer(), oracle); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("config expects 3 and 1")));
  EXPECT_THAT([&] { DiffusionPlanner(planner_config(), planner_normalizer(), oracle, -1.0f); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("noise_scale must be finite")));
  DiffusionPlanner planner(planner_config(), planner_normalizer(), oracle);
  Rng rng(0);
  EXPECT_THAT(
      [&] { planner.plan(RowMatrix::Zero(3, 2), rng); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("obs_history is (3, 2), expected (2, 2)")));
}

}  // namespace
}  // namespace ddpm_policy
