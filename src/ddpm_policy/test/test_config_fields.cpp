#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ddpm_policy/config_fields.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

Config unusual_config() {
  Config config;
  config.obs_dim = 25;
  config.action_dim = 7;
  config.horizon = 12;
  config.beta_schedule = BetaSchedule::kLinear;
  config.beta_end = 0.015;
  config.sampler = SamplerKind::kDdim;
  config.inference_steps = 10;
  config.clip_sample = false;
  config.learning_rate = 3.3e-4f;
  config.seed = 18446744073709551615ull;
  return config;
}

TEST(ConfigFields, MetadataRoundTripKeepsEveryField) {
  const Config original = unusual_config();
  const auto metadata = config_to_metadata(original);
  EXPECT_EQ(metadata.at("config.beta_schedule"), "linear");
  EXPECT_EQ(metadata.at("config.sampler"), "ddim");
  const Config restored = config_from_metadata(metadata, "policy.safetensors");
  EXPECT_EQ(config_to_metadata(restored), metadata);
  EXPECT_EQ(restored.seed, original.seed);
  EXPECT_EQ(restored.learning_rate, original.learning_rate);
  EXPECT_EQ(restored.beta_end, original.beta_end);
}

TEST(ConfigFields, MissingOrMalformedEntriesNameTheFileAndKey) {
  auto metadata = config_to_metadata(unusual_config());
  metadata.erase("config.n_head");
  EXPECT_THAT([&] { config_from_metadata(metadata, "a.safetensors"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("a.safetensors: missing metadata config.n_head")));
  metadata = config_to_metadata(unusual_config());
  metadata["config.horizon"] = "12x";
  EXPECT_THAT([&] { config_from_metadata(metadata, "a.safetensors"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("config.horizon must be a number (got '12x')")));
  metadata = config_to_metadata(unusual_config());
  metadata["config.sampler"] = "euler";
  EXPECT_THAT(
      [&] { config_from_metadata(metadata, "a.safetensors"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("must be ddim or ddpm (got 'euler')")));
  metadata = config_to_metadata(unusual_config());
  metadata["config.n_emb"] = "-4";
  EXPECT_THAT([&] { config_from_metadata(metadata, "a.safetensors"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("a.safetensors: n_emb must be")));
}

}  // namespace
}  // namespace ddpm_policy
