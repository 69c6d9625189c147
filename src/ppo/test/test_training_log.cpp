#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ppo/training_log.hpp"

namespace {
std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

TEST(TrainingLog, WritesCsvHeaderRowsAndJsonLinesWithNullForNan) {
  const std::string csv = testing::TempDir() + "ppo_log.csv";
  const std::string jsonl = testing::TempDir() + "ppo_log.jsonl";
  ppo::UpdateStats stats;
  stats.iteration = 3;
  stats.env_steps = 1200;
  stats.mean_return = -150.5;
  stats.success_rate = std::nan("");
  {
    ppo::TrainingLog log(csv, jsonl);
    log.write(stats);
  }
  {
    ppo::TrainingLog log = ppo::TrainingLog::append(csv, jsonl);
    stats.iteration = 4;
    log.write(stats);
  }
  const std::string csv_text = read(csv);
  EXPECT_THAT(csv_text, testing::StartsWith("iteration,env_steps,episodes,"));
  EXPECT_THAT(csv_text, testing::HasSubstr("\n3,1200,"));
  EXPECT_THAT(csv_text, testing::HasSubstr("\n4,1200,"));
  EXPECT_EQ(std::count(csv_text.begin(), csv_text.end(), '\n'), 3);
  const std::string json_text = read(jsonl);
  EXPECT_THAT(json_text, testing::HasSubstr("\"mean_return\":-150.5"));
  EXPECT_THAT(json_text, testing::HasSubstr("\"success_rate\":null"));
  EXPECT_EQ(std::count(json_text.begin(), json_text.end(), '\n'), 2);
}

TEST(TrainingLog, ProgressLineShowsDashForMissingValues) {
  ppo::UpdateStats stats;
  stats.iteration = 2;
  stats.mean_return = std::nan("");
  stats.mean_length = std::nan("");
  stats.success_rate = 0.25;
  const std::string line = ppo::progress_line(stats, 10);
  EXPECT_THAT(line, testing::HasSubstr("iter 2/10"));
  EXPECT_THAT(line, testing::HasSubstr("return -"));
  EXPECT_THAT(line, testing::HasSubstr("success 25%"));
}

TEST(TrainingLog, EpisodeEndInfoFollowsInJsonAndOnTheProgressLine) {
  ppo::UpdateStats stats;
  stats.iteration = 5;
  EXPECT_EQ(ppo::to_json(stats).find("episode_end_info"), std::string::npos);
  EXPECT_EQ(ppo::episode_end_summary(stats), "");
  stats.episode_end_info = {{"water_in_mouth", 3, 12.5, 40.0}, {"water_spilled", 3, 2.0, 6.0}};
  EXPECT_THAT(ppo::to_json(stats),
              testing::EndsWith(",\"episode_end_info\":{\"water_in_mouth\":{\"episodes\":3,"
                                "\"mean\":12.5,\"max\":40},\"water_spilled\":{\"episodes\":3,"
                                "\"mean\":2,\"max\":6}}}"));
  EXPECT_THAT(ppo::progress_line(stats, 10),
              testing::EndsWith(" | water_in_mouth 12.5 (max 40) | water_spilled 2 (max 6)"));
}

TEST(TrainingLog, UnopenableFileIsReportedWithItsPath) {
  EXPECT_THAT([] { ppo::TrainingLog("/nonexistent/dir/log.csv", ""); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("/nonexistent/dir/log.csv")));
}
