// eval_render: frames and a contact sheet of a recorded evaluation episode, headless.
//   eval_render --run runs/NAME --policy diffusion|ppo|ppo-deterministic --episode K -o frames/
//   eval_render --recording FILE.json -o frames/
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "eval/episode_recording.hpp"
#include "eval/image.hpp"
#include "eval/recording_renderer.hpp"

namespace {

// The pipeline's policy names ("PPO stochastic", ...) by the short names of the command line.
std::string slug_of(const std::string& policy) {
  if (policy == "ppo") return eval::policy_slug("PPO stochastic");
  return eval::policy_slug(policy);
}

std::string recorded_list(const std::filesystem::path& directory) {
  std::string list;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    if (entry.path().extension() == ".json") list += " " + entry.path().filename().string();
  }
  return list.empty() ? " none" : list;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a recorded evaluation episode to PNG frames and a contact sheet"};
  std::string run, policy, recording_file, out = "frames";
  int episode = -1, width = 640, height = 480, keyframes = 6, every = 1;
  bool sheet_only = false;
  app.add_option("--run", run, "run directory (runs/NAME)");
  app.add_option("--policy", policy, "diffusion, ppo (stochastic) or ppo-deterministic");
  app.add_option("--episode", episode, "evaluation episode index (its seed's position)");
  app.add_option("--recording", recording_file,
                 "a recording file instead of --run/--policy/--episode");
  app.add_option("-o,--out", out, "output directory")->capture_default_str();
  app.add_option("--width", width, "frame width, px")->capture_default_str();
  app.add_option("--height", height, "frame height, px")->capture_default_str();
  app.add_option("--keyframes", keyframes, "frames on the contact sheet")->capture_default_str();
  app.add_option("--every", every, "write every N-th frame")->capture_default_str();
  app.add_flag("--sheet-only", sheet_only, "write the contact sheet only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    std::filesystem::path path;
    if (!recording_file.empty()) {
      path = recording_file;
    } else {
      if (run.empty() || policy.empty() || episode < 0) {
        throw std::invalid_argument(
            "need --recording FILE, or --run, --policy and --episode K (K >= 0)");
      }
      path = eval::recording_path(run, slug_of(policy), episode);
      if (!std::filesystem::exists(path)) {
        throw std::invalid_argument(path.string() + " does not exist; recorded episodes in " +
                                    path.parent_path().string() + ":" +
                                    recorded_list(path.parent_path()));
      }
    }
    if (keyframes < 1 || every < 1)
      throw std::invalid_argument("--keyframes and --every must be >= 1");
    const eval::EpisodeRecording recording = eval::read_recording(path);
    eval::RenderOptions options;
    options.width = width;
    options.height = height;
    eval::RecordingRenderer renderer(recording, options);
    const std::filesystem::path directory(out);
    int written = 0;
    if (!sheet_only) {
      for (int f = 0; f < renderer.frame_count(); f += every) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", f);
        eval::write_png(directory / name, renderer.frame(f));
        ++written;
      }
    }
    eval::write_png(directory / "contact_sheet.png", renderer.contact_sheet(keyframes));
    std::cout << nlohmann::json{{"recording", path.string()},
                                {"task", recording.task},
                                {"policy", recording.policy},
                                {"seed", recording.seed},
                                {"success", recording.success},
                                {"frames_written", written},
                                {"contact_sheet", (directory / "contact_sheet.png").string()}}
                     .dump()
              << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
