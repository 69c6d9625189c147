#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ddpm_policy/sampler.hpp"

namespace ddpm_policy {
namespace {

/// The exact noise predictor E[eps | x_t] when every feature j of x0 is N(mean_j, std_j^2).
class GaussianOracle : public NoisePredictor {
 public:
  GaussianOracle(const NoiseSchedule& schedule, Eigen::RowVectorXf mean, Eigen::RowVectorXf std)
      : schedule_(schedule), mean_(std::move(mean)), std_(std::move(std)) {}
  RowMatrix predict_noise(const RowMatrix& noisy, int t, const RowMatrix&) override {
    const float a = static_cast<float>(std::sqrt(schedule_.alpha_bar(t)));
    const float b = static_cast<float>(std::sqrt(1.0 - schedule_.alpha_bar(t)));
    const Eigen::RowVectorXf denominator = (a * a * std_.array().square() + b * b).matrix();
    return b * ((noisy.rowwise() - a * mean_).array().rowwise() / denominator.array()).matrix();
  }

 private:
  const NoiseSchedule& schedule_;
  Eigen::RowVectorXf mean_;
  Eigen::RowVectorXf std_;
};

Eigen::RowVectorXf row(std::initializer_list<float> values) {
  Eigen::RowVectorXf v(values.size());
  int i = 0;
  for (const float value : values) v[i++] = value;
  return v;
}

TEST(Sampler, PredictOriginalInvertsForwardNoising) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  Rng rng(1);
  const RowMatrix x0 = standard_normal(6, 3, rng) * 0.3f;
  const RowMatrix noise = standard_normal(6, 3, rng);
  for (const int t : {0, 50, 95}) {
    const RowMatrix noisy = schedule.add_noise(x0, noise, {t, t});
    const RowMatrix recovered = predict_original(schedule, noise, t, noisy, false);
    EXPECT_LT((recovered - x0).cwiseAbs().maxCoeff(), 2e-3f * (1 + t / 10)) << t;
  }
}

TEST(Sampler, PredictOriginalClipsToUnitRange) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  const RowMatrix x_t = RowMatrix::Constant(2, 2, 3.0f);
  const RowMatrix eps = RowMatrix::Zero(2, 2);
  EXPECT_GT(predict_original(schedule, eps, 10, x_t, false).minCoeff(), 1.0f);
  EXPECT_FLOAT_EQ(predict_original(schedule, eps, 10, x_t, true).maxCoeff(), 1.0f);
}

TEST(Sampler, UnclippedDdpmStepIsTheClosedFormMeanPlusPosteriorNoise) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  Rng rng(2);
  const RowMatrix x_t = standard_normal(5, 2, rng);
  const RowMatrix eps = standard_normal(5, 2, rng);
  for (const int t : {0, 1, 40, 99}) {
    Rng step_rng(9);
    const RowMatrix next = ddpm_step(schedule, eps, t, x_t, false, step_rng);
    const double beta = schedule.beta(t);
    const RowMatrix mean =
        static_cast<float>(1.0 / std::sqrt(schedule.alpha(t))) *
        (x_t - static_cast<float>(beta / std::sqrt(1.0 - schedule.alpha_bar(t))) * eps);
    Rng noise_rng(9);
    const RowMatrix z = standard_normal(5, 2, noise_rng);
    const float sigma = t > 0 ? static_cast<float>(std::sqrt(schedule.posterior_variance(t))) : 0;
    EXPECT_LT((next - (mean + sigma * z)).cwiseAbs().maxCoeff(), 1e-4f) << t;
  }
}

TEST(Sampler, DdimTimestepsFollowDiffusersSpacing) {
  EXPECT_EQ(ddim_timesteps(100, 8), (std::vector<int>{84, 72, 60, 48, 36, 24, 12, 0}));
  EXPECT_EQ(ddim_timesteps(100, 10), (std::vector<int>{90, 80, 70, 60, 50, 40, 30, 20, 10, 0}));
  EXPECT_EQ(ddim_timesteps(100, 100).front(), 99);
  EXPECT_THROW(ddim_timesteps(100, 0), std::invalid_argument);
  EXPECT_THROW(ddim_timesteps(100, 101), std::invalid_argument);
}

TEST(Sampler, DdimFinalStepReturnsPredictedOriginal) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  Rng rng(3);
  const RowMatrix x_t = standard_normal(3, 2, rng);
  const RowMatrix eps = standard_normal(3, 2, rng);
  EXPECT_TRUE(ddim_step(schedule, eps, 10, -1, x_t, true)
                  .isApprox(predict_original(schedule, eps, 10, x_t, true)));
}

/// Mean and standard deviation of the sampler's output for N(mean, std^2) data and the exact
/// predictor, with x_T and DDPM's step noise scaled by `noise_scale`. Every step is affine in x_t
/// plus independent noise, so the moments follow a scalar recursion, computed here in double
/// precision independently of the sampler code.
std::pair<double, double> exact_output_moments(const NoiseSchedule& schedule,
                                               const std::vector<int>& timesteps, bool ddpm,
                                               double mean, double std, double noise_scale = 1.0) {
  double m = 0.0;  // x_T ~ N(0, noise_scale^2)
  double v = noise_scale * noise_scale;
  for (std::size_t i = 0; i < timesteps.size(); ++i) {
    const int t = timesteps[i];
    const double a = std::sqrt(schedule.alpha_bar(t));
    const double b = std::sqrt(1.0 - schedule.alpha_bar(t));
    const double denominator = a * a * std * std + b * b;
    // eps_hat = e1 x + e0; x0_hat = (x - b eps_hat) / a = o1 x + o0.
    const double e1 = b / denominator;
    const double e0 = -b * a * mean / denominator;
    const double o1 = (1.0 - b * e1) / a;
    const double o0 = -b * e0 / a;
    double gain = 0.0;
    double shift = 0.0;
    double noise_variance = 0.0;
    if (ddpm) {
      const double abar_prev = schedule.alpha_bar_prev(t);
      const double c0 = std::sqrt(abar_prev) * schedule.beta(t) / (b * b);
      const double ct = std::sqrt(schedule.alpha(t)) * (1.0 - abar_prev) / (b * b);
      gain = c0 * o1 + ct;
      shift = c0 * o0;
      noise_variance = t > 0 ? noise_scale * noise_scale * schedule.posterior_variance(t) : 0.0;
    } else {
      const double abar_prev =
          i + 1 < timesteps.size() ? schedule.alpha_bar(timesteps[i + 1]) : 1.0;
      gain = std::sqrt(abar_prev) * o1 + std::sqrt(1.0 - abar_prev) * e1;
      shift = std::sqrt(abar_prev) * o0 + std::sqrt(1.0 - abar_prev) * e0;
    }
    m = gain * m + shift;
    v = gain * gain * v + noise_variance;
  }
  return {m, std::sqrt(v)};
}

/// DDPM's visiting order: K-1 .. 0.
std::vector<int> every_timestep(int k) {
  std::vector<int> timesteps(k);
  for (int i = 0; i < k; ++i) timesteps[i] = k - 1 - i;
  return timesteps;
}

std::pair<double, double> column_moments(const RowMatrix& samples, int column) {
  const Eigen::VectorXd values = samples.col(column).cast<double>();
  const double mean = values.mean();
  return {mean, std::sqrt((values.array() - mean).square().mean())};
}

TEST(Sampler, DdpmOutputHasTheExactMomentsForGaussianData) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  GaussianOracle oracle(schedule, row({0.3f, -0.4f}), row({0.5f, 0.1f}));
  SampleRequest request;
  request.batch = 2000;
  request.horizon = 2;
  request.action_dim = 2;
  request.clip_sample = false;
  Rng rng(4);
  const RowMatrix samples = sample(schedule, oracle, RowMatrix::Zero(2000, 1), request, rng);
  ASSERT_EQ(samples.rows(), 4000);
  const double means[] = {0.3, -0.4};
  const double stds[] = {0.5, 0.1};
  for (int j = 0; j < 2; ++j) {
    const auto expected =
        exact_output_moments(schedule, every_timestep(100), true, means[j], stds[j]);
    const auto measured = column_moments(samples, j);
    EXPECT_NEAR(measured.first, expected.first, 4.0 * expected.second / std::sqrt(4000.0));
    EXPECT_NEAR(measured.second, expected.second, 4.0 * expected.second / std::sqrt(8000.0));
    // fixed_small lands close to the data distribution, slightly narrow for narrow data.
    EXPECT_NEAR(expected.first, means[j], 0.01);
    EXPECT_NEAR(expected.second, stds[j], 0.2 * stds[j]);
  }
}

TEST(Sampler, DdimIsDeterministicWithTheExactMomentsForGaussianData) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  GaussianOracle oracle(schedule, row({0.5f}), row({0.25f}));
  SampleRequest request;
  request.batch = 4000;
  request.horizon = 1;
  request.action_dim = 1;
  request.kind = SamplerKind::kDdim;
  request.inference_steps = 10;
  request.clip_sample = false;
  Rng first_rng(5);
  Rng second_rng(5);
  const RowMatrix cond = RowMatrix::Zero(4000, 1);
  const RowMatrix first = sample(schedule, oracle, cond, request, first_rng);
  EXPECT_EQ(first, sample(schedule, oracle, cond, request, second_rng));
  const auto expected = exact_output_moments(schedule, ddim_timesteps(100, 10), false, 0.5, 0.25);
  const auto measured = column_moments(first, 0);
  EXPECT_NEAR(measured.first, expected.first, 4.0 * expected.second / std::sqrt(4000.0));
  EXPECT_NEAR(measured.second, expected.second, 4.0 * expected.second / std::sqrt(8000.0));
  EXPECT_NEAR(expected.first, 0.5, 0.03);  // ten DDIM steps: a coarse discretisation
  EXPECT_NEAR(expected.second, 0.25, 0.25 * 0.25);
}

TEST(Sampler, AScaledNoiseNarrowsDdpmToTheExactMomentsAndZeroMakesDdimOnePlan) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  GaussianOracle oracle(schedule, row({0.3f}), row({0.5f}));
  SampleRequest request;
  request.batch = 4000;
  request.horizon = 1;
  request.action_dim = 1;
  request.clip_sample = false;
  request.noise_scale = 0.5f;
  Rng rng(7);
  const RowMatrix cond = RowMatrix::Zero(4000, 1);
  const RowMatrix narrowed = sample(schedule, oracle, cond, request, rng);
  const auto expected = exact_output_moments(schedule, every_timestep(100), true, 0.3, 0.5, 0.5);
  const auto measured = column_moments(narrowed, 0);
  EXPECT_NEAR(measured.first, expected.first, 4.0 * expected.second / std::sqrt(4000.0));
  EXPECT_NEAR(measured.second, expected.second, 4.0 * expected.second / std::sqrt(8000.0));
  EXPECT_LT(expected.second, 0.6 * 0.5);  // well inside the data's spread

  request.kind = SamplerKind::kDdim;
  request.inference_steps = 10;
  request.noise_scale = 0.0f;
  const RowMatrix one_plan = sample(schedule, oracle, cond, request, rng);
  const auto at_zero = exact_output_moments(schedule, ddim_timesteps(100, 10), false, 0.3, 0.5, 0);
  EXPECT_EQ(at_zero.second, 0.0);
  EXPECT_NEAR(one_plan(0, 0), at_zero.first, 1e-5);
  EXPECT_NEAR(at_zero.first, 0.3, 0.03);  // the data's mean
  EXPECT_EQ(one_plan.maxCoeff(), one_plan.minCoeff());
}

TEST(Sampler, DdimRecoversAPointMassInOneStep) {
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(100);
  GaussianOracle oracle(schedule, row({-0.7f, 0.2f}), row({0.0f, 0.0f}));
  SampleRequest request;
  request.batch = 3;
  request.horizon = 4;
  request.action_dim = 2;
  request.kind = SamplerKind::kDdim;
  request.inference_steps = 1;
  Rng rng(6);
  const RowMatrix samples = sample(schedule, oracle, RowMatrix::Zero(3, 5), request, rng);
  EXPECT_LT((samples.col(0).array() + 0.7f).abs().maxCoeff(), 1e-4f);
  EXPECT_LT((samples.col(1).array() - 0.2f).abs().maxCoeff(), 1e-4f);
}

TEST(Sampler, RejectsMismatchedShapes) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  const NoiseSchedule schedule = NoiseSchedule::squaredcos_cap_v2(10);
  EXPECT_THAT(
      [&] { predict_original(schedule, RowMatrix::Zero(2, 2), 0, RowMatrix::Zero(3, 2), true); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("eps_hat shape (2, 2)")));
  GaussianOracle oracle(schedule, row({0.0f}), row({1.0f}));
  SampleRequest request;
  request.batch = 2;
  request.action_dim = 1;
  Rng rng(0);
  EXPECT_THAT([&] { sample(schedule, oracle, RowMatrix::Zero(3, 1), request, rng); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cond rows (3)")));
  for (const float bad : {-0.5f, std::numeric_limits<float>::quiet_NaN()}) {
    request.noise_scale = bad;
    EXPECT_THAT([&] { sample(schedule, oracle, RowMatrix::Zero(2, 1), request, rng); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("noise_scale must be finite")));
  }
}

}  // namespace
}  // namespace ddpm_policy
