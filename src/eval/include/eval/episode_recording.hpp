#pragma once
// Episode recordings: the scene's geometry once and, per step, the pose of every body (poses,
// not pixels), so an episode can be rendered after the evaluation. Files are JSON.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "assistive_sim/scene_view.hpp"
#include "eval/episode_metrics.hpp"

namespace eval {

/// A collider of the recorded scene: its category and its triangles in its own frame.
struct RecordedObject {
  std::string category;
  int entity = -1, link = -1;
  assistive_sim::TriangleMesh mesh;
};

/// The scene after one step (frame 0: after reset).
struct RecordedFrame {
  std::vector<Eigen::Isometry3d> poses;  // (objects) world pose of each object's frame
  std::vector<bool> visible;             // (objects) false once a body left the world
  std::vector<assistive_sim::SceneMarker> markers;
};

struct EpisodeRecording {
  std::string task;    // e.g. "feeding"
  std::string policy;  // the policy's report name
  std::uint64_t seed = 0;
  bool success = false;  // the episode's success (filled by record_episode)
  assistive_sim::SceneCamera camera;
  std::vector<RecordedObject> objects;
  std::vector<RecordedFrame> frames;
};

/// Builds a recording from successive scene views of one episode. Colliders are identified by
/// their address within the episode; one that first appears later is invisible before it.
class SceneRecorder {
 public:
  SceneRecorder(std::string task, std::string policy, std::uint64_t seed);
  /// Appends a frame. Throws std::invalid_argument if the view has no world.
  void capture(const assistive_sim::SceneView& view);
  const EpisodeRecording& recording() const { return recording_; }
  /// The collider of each recorded object (objects[i] is colliders()[i]).
  const std::vector<const void*>& colliders() const { return colliders_; }
  EpisodeRecording take() { return std::move(recording_); }

 private:
  EpisodeRecording recording_;
  std::vector<const void*> colliders_;  // (objects) identity of each recorded object
};

/// run_episode() with a recorder capturing the environment's scene after reset and every step.
/// Throws std::invalid_argument if the environment does not render (no scene world).
EpisodeMetrics record_episode(Environment& environment, Policy& policy, std::uint64_t seed,
                              const EpisodeRequest& request, const std::string& task,
                              const std::string& policy_name, EpisodeRecording& recording);

/// JSON text of a recording; objects that never move are written with one pose.
std::string recording_json(const EpisodeRecording& recording);
/// Parses recording_json() output; throws std::invalid_argument naming `source` and the field.
EpisodeRecording parse_recording_json(const std::string& text, const std::string& source);
/// "PPO stochastic" -> "ppo-stochastic": lower case, every run of other characters one '-'.
std::string policy_slug(const std::string& policy_name);
/// Where a run directory keeps the recording of evaluation episode `episode` (the index of its
/// seed in the evaluation) of a policy: RUN/eval/recordings/<slug>_episode_<K>.json.
std::filesystem::path recording_path(const std::filesystem::path& run, const std::string& slug,
                                     int episode);

void write_recording(const std::filesystem::path& path, const EpisodeRecording& recording);
EpisodeRecording read_recording(const std::filesystem::path& path);

}  // namespace eval
