#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "assistive_sim/env.hpp"
#include "eval/episode_recording.hpp"
#include "eval/recording_renderer.hpp"
#include "eval/sim_environment.hpp"
#include "toy_scene.hpp"

namespace eval {
namespace {

void expect_same_recording(const EpisodeRecording& a, const EpisodeRecording& b) {
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(a.policy, b.policy);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].category, b.objects[i].category);
    EXPECT_EQ(a.objects[i].entity, b.objects[i].entity);
    EXPECT_EQ(a.objects[i].link, b.objects[i].link);
    ASSERT_EQ(a.objects[i].mesh.vertices.size(), b.objects[i].mesh.vertices.size());
    for (std::size_t v = 0; v < a.objects[i].mesh.vertices.size(); ++v) {
      EXPECT_LT((a.objects[i].mesh.vertices[v] - b.objects[i].mesh.vertices[v]).norm(), 1e-6f);
    }
    EXPECT_EQ(a.objects[i].mesh.triangles, b.objects[i].mesh.triangles);
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    EXPECT_EQ(a.frames[f].visible, b.frames[f].visible);
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      if (!a.frames[f].visible[i]) continue;
      // Bullet's float transforms are not exactly orthonormal; the file stores unit quaternions.
      EXPECT_TRUE(a.frames[f].poses[i].isApprox(b.frames[f].poses[i], 1e-6)) << f << " " << i;
    }
    ASSERT_EQ(a.frames[f].markers.size(), b.frames[f].markers.size());
  }
}

TEST(EpisodeRecording, MovingRemovedAndStaticBodiesSurviveTheJsonRoundTrip) {
  test::ToyScene scene;
  SceneRecorder recorder("toy", "PPO stochastic", 42);
  recorder.capture(scene.view());
  scene.move_food(Eigen::Vector3d(0.1, 0.2, 0.9));
  recorder.capture(scene.view());
  scene.remove_food();
  recorder.capture(scene.view());
  const EpisodeRecording& recording = recorder.recording();
  ASSERT_EQ(recording.objects.size(), 3u);
  EXPECT_EQ(recording.frames[2].visible, (std::vector<bool>{true, true, false}));
  EXPECT_TRUE(
      recording.frames[1].poses[2].translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.9), 1e-6));
  const std::string text = recording_json(recording);
  const EpisodeRecording parsed = parse_recording_json(text, "toy.json");
  expect_same_recording(recording, parsed);
  EXPECT_EQ(recording_json(parsed), text);  // a fixed point
  EXPECT_EQ(parsed.frames[0].markers[0].name, "mouth");
}

TEST(EpisodeRecording, ParseNamesTheFileAndTheField) {
  test::ToyScene scene;
  SceneRecorder recorder("toy", "x", 1);
  recorder.capture(scene.view());
  std::string text = recording_json(recorder.recording());
  const std::string bad = text.replace(text.find("\"triangles\":["), 13, "\"triangles\":[99999,");
  try {
    parse_recording_json(bad, "bad.json");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
    EXPECT_NE(message.find("objects[0]"), std::string::npos) << message;
  }
  EXPECT_THROW(parse_recording_json("{}", "empty.json"), std::invalid_argument);
  EXPECT_THROW(read_recording("/nonexistent/recording.json"), std::invalid_argument);
}

TEST(EpisodeRecording, PathsFollowThePolicySlug) {
  EXPECT_EQ(policy_slug("PPO stochastic"), "ppo-stochastic");
  EXPECT_EQ(policy_slug("Diffusion"), "diffusion");
  EXPECT_EQ(policy_slug("  A / b__c "), "a-b-c");
  EXPECT_EQ(recording_path("runs/x", "diffusion", 3),
            std::filesystem::path("runs/x/eval/recordings/diffusion_episode_3.json"));
}

}  // namespace
}  // namespace eval

namespace eval {
namespace {

// A deterministic policy that moves every joint: a different sinusoid per joint.
class SwayPolicy : public Policy {
 public:
  void reset(std::uint64_t) override { step_ = 0; }
  Eigen::VectorXd act(const Eigen::VectorXd&) override {
    Eigen::VectorXd action(7);
    for (int j = 0; j < 7; ++j) action[j] = std::sin(0.3 * step_ + j);
    ++step_;
    return action;
  }

 private:
  int step_ = 0;
};

TEST(EpisodeRecording, RecordThenRenderReproducesTheLiveFeedingEpisode) {
  SimEnvironment environment(assistive_sim::Env::make("feeding"));
  SwayPolicy policy;
  EpisodeRequest request;
  request.max_steps = 25;
  // Live: the colliders' poses straight from the scene at every step, and a live render of step 10.
  std::vector<std::vector<assistive_sim::SceneObject>> live;
  SceneRecorder recorder("feeding", "sway", 11);
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.lighting = false;  // label colours: a pixel differs only where coverage does
  Image live_frame;
  Camera camera;
  const EpisodeMetrics metrics = run_episode(environment, policy, 11, request, [&](int step) {
    const assistive_sim::SceneView view = environment.scene_view();
    live.push_back(assistive_sim::scene_objects(view));
    recorder.capture(view);
    if (step == 10) {
      SceneRecorder single("feeding", "sway", 11);
      single.capture(view);
      RecordingRenderer renderer(single.recording(), options);
      camera = renderer.camera();
      live_frame = renderer.frame(0);
    }
  });
  ASSERT_EQ(static_cast<int>(live.size()), metrics.length + 1);

  const auto path = std::filesystem::temp_directory_path() / "eval_test_feeding_recording.json";
  write_recording(path, recorder.recording());
  const EpisodeRecording replay = read_recording(path);
  std::filesystem::remove(path);
  ASSERT_EQ(replay.frames.size(), live.size());
  int moving = 0;
  for (std::size_t f = 0; f < live.size(); ++f) {
    int visible = 0;
    for (bool v : replay.frames[f].visible) visible += v;
    ASSERT_EQ(visible, static_cast<int>(live[f].size())) << "frame " << f;
    for (const assistive_sim::SceneObject& object : live[f]) {
      const auto& colliders = recorder.colliders();
      const std::size_t i =
          std::find(colliders.begin(), colliders.end(), object.collider) - colliders.begin();
      ASSERT_LT(i, colliders.size());
      ASSERT_TRUE(replay.frames[f].visible[i]);
      EXPECT_EQ(replay.objects[i].category, object.category);
      EXPECT_TRUE(replay.frames[f].poses[i].isApprox(object.pose, 1e-6)) << f << ", " << i;
      moving += !replay.frames[f].poses[i].isApprox(replay.frames[0].poses[i], 1e-9);
    }
  }
  EXPECT_GT(moving, 0);  // the arm moved, so the poses compared are not all the first ones

  RecordingRenderer renderer(replay, options);
  renderer.set_camera(camera);
  const Image replayed = renderer.frame(10);
  ASSERT_EQ(replayed.width, live_frame.width);
  int differing = 0;
  for (std::size_t i = 0; i < replayed.rgb.size(); i += 3) {
    differing += replayed.rgb[i] != live_frame.rgb[i] ||
                 replayed.rgb[i + 1] != live_frame.rgb[i + 1] ||
                 replayed.rgb[i + 2] != live_frame.rgb[i + 2];
  }
  // Vertices are stored to the micrometre and rotations as unit quaternions, so only a few
  // pixels on silhouettes (a sample point within rounding of an edge) may change.
  EXPECT_LE(differing, static_cast<int>(replayed.rgb.size() / 3 / 1000))
      << "pixels differing between the live and the replayed frame 10";

  // record_episode gives the same metrics as the unrecorded episode.
  EpisodeRecording recorded;
  const EpisodeMetrics again =
      record_episode(environment, policy, 11, request, "feeding", "sway", recorded);
  EXPECT_EQ(again.length, metrics.length);
  EXPECT_EQ(again.episode_return, metrics.episode_return);
  EXPECT_EQ(recorded.frames.size(), live.size());
  EXPECT_EQ(recorded.success, metrics.success);
}

}  // namespace
}  // namespace eval
