#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "assistive_sim/env.hpp"
#include "eval/episode_recording.hpp"
#include "eval/recording_renderer.hpp"
#include "eval/renderer.hpp"
#include "toy_scene.hpp"

namespace eval {
namespace {

Camera front_camera() {
  Camera camera;
  camera.eye = Eigen::Vector3d(0, -3, 0.5);
  camera.target = Eigen::Vector3d(0, 0, 0.5);
  return camera;
}

Rgb pixel_at(const Image& image, const Camera& camera, const Eigen::Vector3d& p) {
  Eigen::Vector2d pixel;
  EXPECT_TRUE(camera.project(p, image.width, image.height, pixel));
  return image.at(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
}

TEST(Camera, ProjectsTheTargetToTheCentreAndKeepsRightAndUp) {
  const Camera camera = front_camera();
  Eigen::Vector2d pixel;
  ASSERT_TRUE(camera.project(camera.target, 640, 480, pixel));
  EXPECT_NEAR(pixel.x(), 320, 1e-9);
  EXPECT_NEAR(pixel.y(), 240, 1e-9);
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.5, 0, 0.8), 640, 480, pixel));
  EXPECT_GT(pixel.x(), 320);  // +x is to the right seen from -y
  EXPECT_LT(pixel.y(), 240);  // +z is up
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, -4, 0.5), 640, 480, pixel));  // behind
}

TEST(Renderer, UnlitSceneHasEachBodyWhereItsPositionProjects) {
  test::ToyScene scene;
  SceneRecorder recorder("toy", "none", 0);
  recorder.capture(scene.view());
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.lighting = false;
  RecordingRenderer renderer(recorder.recording(), options);
  const Camera camera = front_camera();
  renderer.set_camera(camera);
  const Image image = renderer.frame(0);
  EXPECT_EQ(pixel_at(image, camera, test::ToyScene::robot_position()),
            to_rgb(category_colour("robot")));
  EXPECT_EQ(pixel_at(image, camera, test::ToyScene::human_position()),
            to_rgb(category_colour("human")));
  EXPECT_EQ(pixel_at(image, camera, Eigen::Vector3d(0, 0, 1.0)), to_rgb(category_colour("food")));
  // The marker sits in front of the human sphere.
  EXPECT_EQ(pixel_at(image, camera, Eigen::Vector3d(-0.5, -0.2, 0.55)),
            to_rgb(category_colour("mouth")));
  EXPECT_EQ(image.at(2, 2), to_rgb(options.background));
  EXPECT_EQ(pixel_at(image, camera, Eigen::Vector3d(0, 0, 0.5)), to_rgb(options.background));
  // The box's silhouette on its centre row: the back-left and the front-right vertical edges
  // (the camera looks from x = 0 at a box spanning x 0.3 .. 0.7, y -0.2 .. 0.2).
  Eigen::Vector2d left, right;
  camera.project(Eigen::Vector3d(0.3, 0.2, 0.5), 320, 240, left);
  camera.project(Eigen::Vector3d(0.7, -0.2, 0.5), 320, 240, right);
  const int y = static_cast<int>(left.y());
  int first = -1, last = -1;
  for (int x = 0; x < image.width; ++x) {
    if (image.at(x, y) == to_rgb(category_colour("robot"))) {
      if (first < 0) first = x;
      last = x;
    }
  }
  EXPECT_NEAR(first, left.x(), 1.5);
  EXPECT_NEAR(last + 1, right.x(), 1.5);
}

TEST(Renderer, LitSceneIsShadedNotBlankOrBlack) {
  test::ToyScene scene;
  SceneRecorder recorder("toy", "none", 0);
  recorder.capture(scene.view());
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  RecordingRenderer renderer(recorder.recording(), options);
  renderer.set_camera(front_camera());
  const Image image = renderer.frame(0);
  const Rgb background = to_rgb(options.background);
  int foreground = 0, black = 0;
  std::set<int> shades;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      foreground += c != background;
      black += c.r < 10 && c.g < 10 && c.b < 10;
      shades.insert(c.r << 16 | c.g << 8 | c.b);
    }
  }
  EXPECT_GT(foreground, image.width * image.height / 50);
  EXPECT_EQ(black, 0);
  EXPECT_GT(shades.size(), 10u);  // flat-shaded facets of the spheres differ in brightness
  // The robot's pixel is a darker or lighter version of its colour, bluish as robot's.
  const Rgb robot = pixel_at(image, front_camera(), test::ToyScene::robot_position());
  EXPECT_GT(robot.b, robot.r);
}

TEST(RecordingRenderer, ContactSheetHoldsTheRequestedKeyframesInOrder) {
  test::ToyScene scene;
  SceneRecorder recorder("toy", "none", 0);
  for (int step = 0; step <= 8; ++step) {
    scene.move_food(Eigen::Vector3d(-0.6 + 0.15 * step, 0, 1.0));
    recorder.capture(scene.view());
  }
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  RecordingRenderer renderer(recorder.recording(), options);
  renderer.set_camera(front_camera());
  ContactSheetLayout layout;
  layout.gap = 3;
  const Image sheet = renderer.contact_sheet(5, layout);
  EXPECT_EQ(sheet.width, 3 + 5 * (64 + 3));
  EXPECT_EQ(sheet.height, 3 + 48 + 3);
  const std::vector<int> steps = keyframe_steps(8, 5);
  ASSERT_EQ(steps, (std::vector<int>{0, 2, 4, 6, 8}));
  for (int tile = 0; tile < 5; ++tile) {
    const Image expected = renderer.frame(steps[tile]);
    int x0 = 0, y0 = 0;
    contact_sheet_tile_origin(tile, 5, 64, 48, layout, x0, y0);
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x) ASSERT_EQ(sheet.at(x0 + x, y0 + y), expected.at(x, y)) << tile;
    }
  }
  EXPECT_FALSE(renderer.frame(0) == renderer.frame(8));  // the food moved across the picture
  EXPECT_THROW(renderer.frame(9), std::out_of_range);
}

TEST(Renderer, RejectsBadSizes) {
  RenderOptions options;
  options.width = 0;
  EXPECT_THROW(Renderer{options}, std::invalid_argument);
}

}  // namespace
}  // namespace eval

namespace eval {
namespace {

// Renders `task`'s scene after reset(seed) unlit with the task's camera and checks that the
// centres of the objects of each category in `categories` (and of the markers named `marker`)
// project inside the image, at least half of them onto their own colour (the others are hidden
// behind other bodies: the far arm, fingers behind the tool).
void expect_scene_where_it_projects(const std::string& task, std::uint64_t seed,
                                    const std::vector<std::string>& categories,
                                    const std::string& marker) {
  assistive_sim::Env env = assistive_sim::Env::make(task);
  env.reset(seed);
  SceneRecorder recorder(task, "none", seed);
  recorder.capture(env.task().scene_view());
  const EpisodeRecording& recording = recorder.recording();
  ASSERT_TRUE(recording.camera.set) << task << ": the task's fixed camera";
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.lighting = false;
  RecordingRenderer renderer(recording, options);
  const Image image = renderer.frame(0);
  const auto lands_on = [&](const Eigen::Vector3d& point, const std::string& category) {
    Eigen::Vector2d pixel;
    const bool inside = renderer.camera().project(point, image.width, image.height, pixel) &&
                        pixel.x() >= 0 && pixel.x() < image.width && pixel.y() >= 0 &&
                        pixel.y() < image.height;
    EXPECT_TRUE(inside) << task << " " << category << " at " << point.transpose();
    return inside && image.at(static_cast<int>(pixel.x()), static_cast<int>(pixel.y())) ==
                         to_rgb(category_colour(category));
  };
  for (const std::string& category : categories) {
    int objects = 0, hits = 0;
    for (std::size_t i = 0; i < recording.objects.size(); ++i) {
      if (recording.objects[i].category != category) continue;
      ++objects;
      hits += lands_on(object_centre(recording, static_cast<int>(i), 0), category);
    }
    ASSERT_GT(objects, 3) << task << " " << category;
    EXPECT_GE(hits, objects / 2) << task << " " << category << ": " << hits << " of " << objects;
  }
  if (marker.empty()) return;
  int markers = 0, hits = 0;
  for (const assistive_sim::SceneMarker& m : recording.frames[0].markers) {
    if (m.name != marker) continue;
    ++markers;
    hits += lands_on(m.position, marker);
  }
  ASSERT_GT(markers, 0) << task << " " << marker;
  EXPECT_GE(hits, markers / 2) << task << " " << marker << ": " << hits << " of " << markers;
}

TEST(Renderer, FeedingSceneShowsRobotAndPersonWhereTheyProject) {
  expect_scene_where_it_projects("feeding", 7, {"robot", "human"}, "");
}

TEST(Renderer, DrinkingSceneShowsRobotPersonAndMouthWhereTheyProject) {
  expect_scene_where_it_projects("drinking", 5, {"robot", "human"}, "mouth");
}

// Its targets (stomach, waist) lie inside the torso, hidden.
TEST(Renderer, ArmManipulationSceneShowsRobotAndPersonWhereTheyProject) {
  expect_scene_where_it_projects("arm_manipulation", 5, {"robot", "human"}, "");
}

TEST(Renderer, BedBathingSceneShowsRobotPersonAndTargetsWhereTheyProject) {
  expect_scene_where_it_projects("bed_bathing", 3, {"robot", "human"}, "target");
}

}  // namespace
}  // namespace eval
