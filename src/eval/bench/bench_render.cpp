// Frame render time of a Feeding scene (OSMesa, one thread) at several resolutions, and the
// cost of capturing the scene per step; one JSON line per figure.
//   eval_bench_render [--frames N]
#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "assistive_sim/env.hpp"
#include "eval/episode_recording.hpp"
#include "eval/recording_renderer.hpp"

namespace {

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * (values.size() - 1))];
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 30;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
  }
  try {
    assistive_sim::Env env = assistive_sim::Env::make("feeding");
    env.reset(1001);
    eval::SceneRecorder recorder("feeding", "zero", 1001);
    std::vector<double> capture_ms;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.action_size());
    for (int step = 0; step <= 20; ++step) {
      if (step > 0) env.step(zero);
      const auto start = std::chrono::steady_clock::now();
      recorder.capture(env.task().scene_view());
      capture_ms.push_back(milliseconds_since(start));
    }
    const eval::EpisodeRecording recording = recorder.take();
    std::size_t triangles = 0;
    for (const eval::RecordedObject& object : recording.objects)
      triangles += object.mesh.triangles.size();
    std::cout << "{\"bench\": \"scene_capture\", \"task\": \"feeding\", \"objects\": "
              << recording.objects.size() << ", \"triangles\": " << triangles
              << ", \"first_capture_ms\": " << capture_ms.front()
              << ", \"median_step_capture_ms\": "
              << percentile(std::vector<double>(capture_ms.begin() + 1, capture_ms.end()), 0.5)
              << ", \"recording_json_bytes\": " << eval::recording_json(recording).size() << "}"
              << std::endl;
    for (const auto& [width, height] :
         std::vector<std::pair<int, int>>{{320, 240}, {640, 480}, {1280, 720}}) {
      eval::RenderOptions options;
      options.width = width;
      options.height = height;
      eval::RecordingRenderer renderer(recording, options);
      renderer.frame(0);  // warm-up: shader compilation, buffer allocation
      std::vector<double> ms;
      for (int f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        renderer.frame(f % renderer.frame_count());
        ms.push_back(milliseconds_since(start));
      }
      const auto start = std::chrono::steady_clock::now();
      const std::string png = eval::encode_png(renderer.frame(0));
      const double png_ms = milliseconds_since(start) - percentile(ms, 0.5);
      std::cout << "{\"bench\": \"render_frame\", \"task\": \"feeding\", \"width\": " << width
                << ", \"height\": " << height << ", \"frames\": " << frames
                << ", \"median_ms\": " << percentile(ms, 0.5)
                << ", \"p95_ms\": " << percentile(ms, 0.95) << ", \"png_encode_ms\": " << png_ms
                << ", \"png_bytes\": " << png.size() << "}" << std::endl;
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
