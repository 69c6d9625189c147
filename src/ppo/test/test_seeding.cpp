#include <gtest/gtest.h>

#include <set>

#include "ppo/seeding.hpp"
#include "ppo/vector_env.hpp"

TEST(Seeding, MixSeedSeparatesSeedsAndStreams) {
  EXPECT_NE(ppo::mix_seed(1, 0), ppo::mix_seed(1, 1));
  EXPECT_NE(ppo::mix_seed(1, 0), ppo::mix_seed(2, 0));
  EXPECT_EQ(ppo::mix_seed(5, 9), ppo::mix_seed(5, 9));
  EXPECT_NE(ppo::stream_seed(1, ppo::SeedStream::kEnvs),
            ppo::stream_seed(1, ppo::SeedStream::kIteration));
}

TEST(Seeding, EpisodeSeedsOfARunAreDistinct) {
  std::set<std::uint64_t> seeds;
  for (std::size_t env = 0; env < 16; ++env)
    for (std::uint64_t episode = 0; episode < 256; ++episode)
      seeds.insert(ppo::episode_seed(42, env, episode));
  EXPECT_EQ(seeds.size(), 16u * 256u);
}
