// eval_render end to end: a recorded toy episode becomes frames and a contact sheet; bad input
// prints "error: ..." and exits with status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "eval/episode_recording.hpp"
#include "eval/image.hpp"
#include "toy_scene.hpp"

namespace eval {
namespace {

int run(const std::string& arguments) {
  const int status = std::system((std::string(EVAL_RENDER_APP) + " " + arguments).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RenderApp, WritesEveryFrameAndASheetOfTheRequestedKeyframes) {
  const auto directory = std::filesystem::temp_directory_path() / "eval_test_render_app";
  std::filesystem::remove_all(directory);
  test::ToyScene scene;
  SceneRecorder recorder("toy", "Diffusion", 3);
  for (int step = 0; step < 5; ++step) {
    scene.move_food(Eigen::Vector3d(0.1 * step, 0, 1.0));
    recorder.capture(scene.view());
  }
  write_recording(directory / "run/eval/recordings/diffusion_episode_3.json", recorder.recording());
  ASSERT_EQ(run("--run " + (directory / "run").string() +
                " --policy diffusion --episode 3 --width 48 --height 32 --keyframes 4 -o " +
                (directory / "frames").string() + " > /dev/null"),
            0);
  for (int f = 0; f < 5; ++f) {
    const Image frame = read_png(directory / "frames" / ("frame_000" + std::to_string(f) + ".png"));
    EXPECT_EQ(frame.width, 48);
    EXPECT_EQ(frame.height, 32);
  }
  const Image sheet = read_png(directory / "frames/contact_sheet.png");
  EXPECT_EQ(sheet.width, 4 + 4 * (48 + 4));  // ContactSheetLayout's default gap
  EXPECT_EQ(run("--run " + (directory / "run").string() + " --policy ppo --episode 3 2> /dev/null"),
            2);  // not recorded
  EXPECT_EQ(run("--recording " + (directory / "missing.json").string() + " 2> /dev/null"), 2);
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace eval
