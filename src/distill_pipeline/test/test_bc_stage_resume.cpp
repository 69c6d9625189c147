// The bc stage resumes exactly: stopped right after its first epoch checkpoint and rerun, it ends
// with the policy and loss log of a run never interrupted, and removes its checkpoint.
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

TEST(BcStageResume, AnInterruptedBcStageEndsWithTheUninterruptedPolicy) {
  const auto [reference, resumed] =
      distill_pipeline::testing::twin_runs_finished_up_to("filter", "bc_resume");
  distill_pipeline::RunRequest finish = tiny_request(reference);
  finish.stop_after_stage = "bc";
  distill_pipeline::run_pipeline(finish);

  distill_pipeline::RunRequest request = tiny_request(resumed);
  ASSERT_GT(request.config.bc->epochs, 1) << "the tiny preset must train bc past one epoch";
  request.stop_after_stage = "bc";
  request.interrupt_bc_after_epoch = 1;
  EXPECT_THROW(distill_pipeline::run_pipeline(request), distill_pipeline::Interrupted);
  EXPECT_TRUE(std::filesystem::exists(resumed / files::kBcCheckpoint));
  EXPECT_FALSE(std::filesystem::exists(resumed / files::kBcPolicy));
  request.interrupt_bc_after_epoch = -1;
  std::ostringstream log;
  request.log = &log;
  distill_pipeline::run_pipeline(request);
  EXPECT_THAT(log.str(), testing::HasSubstr("bc: resuming from"));
  EXPECT_THAT(log.str(), testing::HasSubstr("after epoch 1"));

  for (const char* file : {files::kBcPolicy, files::kBcLoss}) {
    EXPECT_FALSE(read_file(reference / file).empty()) << file;
    EXPECT_EQ(read_file(resumed / file), read_file(reference / file)) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(resumed / files::kBcCheckpoint));
  EXPECT_FALSE(std::filesystem::exists(reference / files::kBcCheckpoint));
  std::filesystem::remove_all(reference);
  std::filesystem::remove_all(resumed);
}

}  // namespace
