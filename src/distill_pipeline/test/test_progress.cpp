#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "distill_pipeline/progress.hpp"

namespace {

TEST(FormatDuration, UsesTheTwoLargestUnits) {
  EXPECT_EQ(distill_pipeline::format_duration(0.4), "0s");
  EXPECT_EQ(distill_pipeline::format_duration(45), "45s");
  EXPECT_EQ(distill_pipeline::format_duration(119), "1m59s");
  EXPECT_EQ(distill_pipeline::format_duration(7380), "2h03m");
}

TEST(Progress, LinesShowCountShareRateEtaAndDetail) {
  std::ostringstream out;
  distill_pipeline::Progress progress(out, "ppo", "steps", 400, 0, 3600.0);
  const std::string line = progress.line(100, "success 0.12");
  EXPECT_THAT(line, testing::StartsWith("[ppo] 100/400 steps (25.0 %) | "));
  EXPECT_THAT(line, testing::HasSubstr("steps/s | ETA "));
  EXPECT_THAT(line, testing::EndsWith(" | success 0.12"));
  EXPECT_THAT(progress.line(400, ""), testing::HasSubstr("done in"));
}

TEST(Progress, PrintsTheFirstAndTheLastUpdateButThrottlesTheRest) {
  std::ostringstream out;
  distill_pipeline::Progress progress(out, "eval", "episodes", 3, 0, 3600.0);
  progress.update(1);
  progress.update(2);
  progress.update(3);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_THAT(text, testing::HasSubstr("[eval] 1/3"));
  EXPECT_THAT(text, testing::HasSubstr("[eval] 3/3"));
}

}  // namespace
