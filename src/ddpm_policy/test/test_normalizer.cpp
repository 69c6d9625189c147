#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ddpm_policy/normalizer.hpp"
#include "ddpm_policy/random.hpp"

namespace ddpm_policy {
namespace {

TEST(MinMaxNormalizer, MapsEachFeatureRangeOntoMinusOneToOne) {
  Rng rng(11);
  RowMatrix samples = standard_normal(200, 3, rng);
  samples.col(1) = samples.col(1) * 40.0f + RowMatrix::Constant(200, 1, 7.0f);
  const MinMaxNormalizer normalizer = MinMaxNormalizer::fit(samples);
  const RowMatrix normalized = normalizer.normalize(samples);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(normalized.col(j).minCoeff(), -1.0f, 1e-5f);
    EXPECT_NEAR(normalized.col(j).maxCoeff(), 1.0f, 1e-5f);
  }
  EXPECT_LT((normalizer.unnormalize(normalized) - samples).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(MinMaxNormalizer, ConstantFeatureMapsToZeroWithUnitScale) {
  RowMatrix samples(3, 2);
  samples << 1.0f, 5.0f, 2.0f, 5.0f, 3.0f, 5.00001f;
  const MinMaxNormalizer normalizer = MinMaxNormalizer::fit(samples);
  EXPECT_FLOAT_EQ(normalizer.scale()[1], 1.0f);
  EXPECT_FLOAT_EQ(normalizer.offset()[1], -5.0f);
  EXPECT_NEAR(normalizer.normalize(samples)(0, 1), 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(normalizer.scale()[0], 1.0f);  // range 2 -> scale 2/2
  EXPECT_FLOAT_EQ(normalizer.offset()[0], -2.0f);
}

TEST(MinMaxNormalizer, RestoresFromSavedParameters) {
  Rng rng(12);
  const MinMaxNormalizer fitted = MinMaxNormalizer::fit(standard_normal(10, 4, rng));
  const MinMaxNormalizer restored =
      MinMaxNormalizer::from_parameters(fitted.scale(), fitted.offset(), "normalizer.obs");
  const RowMatrix x = standard_normal(3, 4, rng);
  EXPECT_EQ(restored.normalize(x), fitted.normalize(x));
}

TEST(MinMaxNormalizer, RejectsBadInput) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  Rng rng(13);
  const MinMaxNormalizer normalizer = MinMaxNormalizer::fit(standard_normal(5, 3, rng));
  EXPECT_THAT(
      [&] { normalizer.normalize(RowMatrix::Zero(2, 4)); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("expected 3 features per row, got 4")));
  EXPECT_THROW(MinMaxNormalizer::fit(RowMatrix(0, 3)), std::invalid_argument);
  RowMatrix bad = RowMatrix::Zero(2, 2);
  bad(1, 1) = std::nanf("");
  EXPECT_THROW(MinMaxNormalizer::fit(bad), std::invalid_argument);
  EXPECT_THAT(
      [] {
        MinMaxNormalizer::from_parameters(Eigen::RowVectorXf::Zero(2), Eigen::RowVectorXf::Zero(2),
                                          "normalizer.action");
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("normalizer.action")));
}

}  // namespace
}  // namespace ddpm_policy
