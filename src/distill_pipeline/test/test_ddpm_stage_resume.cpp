// The ddpm stage resumes exactly: stopped right after its first epoch checkpoint and rerun, it
// ends with the diffusion checkpoint, loss log, episodes and report of a run never interrupted.
// Both runs start from one copy of the same finished ppo, collect and filter stages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "distill_pipeline/pipeline.hpp"
#include "distill_pipeline/stages.hpp"
#include "tiny_run.hpp"

namespace {

namespace files = distill_pipeline::run_files;
using distill_pipeline::testing::read_file;
using distill_pipeline::testing::tiny_request;

TEST(DdpmStageResume, AnInterruptedDdpmStageEndsWithTheUninterruptedCheckpointAndReport) {
  const auto [reference, resumed] =
      distill_pipeline::testing::twin_runs_finished_up_to("filter", "ddpm_resume");

  distill_pipeline::run_pipeline(tiny_request(reference));

  distill_pipeline::RunRequest request = tiny_request(resumed);
  ASSERT_GT(request.config.ddpm.epochs, 1) << "the tiny preset must train past one epoch";
  request.interrupt_ddpm_after_epoch = 1;
  EXPECT_THROW(distill_pipeline::run_pipeline(request), distill_pipeline::Interrupted);
  const std::string checkpoint_at_interrupt = read_file(resumed / files::kDdpmCheckpoint);
  EXPECT_FALSE(checkpoint_at_interrupt.empty());
  EXPECT_FALSE(std::filesystem::exists(resumed / files::kEpisodes));
  request.interrupt_ddpm_after_epoch = -1;
  std::ostringstream log;
  request.log = &log;
  distill_pipeline::run_pipeline(request);
  EXPECT_THAT(log.str(), testing::HasSubstr("[filter] finished earlier; skipped"));
  EXPECT_THAT(log.str(), testing::HasSubstr("[ddpm] starting"));

  // Weights, EMA, optimiser moments, dropout generators and the epoch's batches all continued
  // from the epoch-1 checkpoint: every later file is byte-identical to the uninterrupted run's.
  EXPECT_NE(read_file(resumed / files::kDdpmCheckpoint), checkpoint_at_interrupt);
  for (const char* file : {files::kDdpmCheckpoint, files::kDdpmLoss, files::kEpisodes,
                           files::kReportJson, files::kReportMarkdown}) {
    EXPECT_EQ(read_file(resumed / file), read_file(reference / file)) << file;
  }
  EXPECT_FALSE(read_file(reference / files::kReportMarkdown).empty());
  std::filesystem::remove_all(reference);
  std::filesystem::remove_all(resumed);
}

}  // namespace
