#pragma once
// Frames and contact sheets of a recorded episode (or of a live scene captured as one frame).
#include <vector>

#include "eval/episode_recording.hpp"
#include "eval/image.hpp"
#include "eval/renderer.hpp"

namespace eval {

/// A camera that looks at the centre of the robot and the person in frame 0 (every object when
/// neither is recorded) from the front-right and above, far enough to fit them in the image.
Camera framing_camera(const EpisodeRecording& recording, double aspect);

/// The recording's camera suggestion when the task gave one, framing_camera() otherwise.
Camera recording_camera(const EpisodeRecording& recording, double aspect);

/// The world-space centre of the vertices of object `index` at `frame`.
Eigen::Vector3d object_centre(const EpisodeRecording& recording, int index, int frame);

class RecordingRenderer {
 public:
  /// Keeps a reference to `recording`, which must outlive the renderer.
  RecordingRenderer(const EpisodeRecording& recording, const RenderOptions& options = {});

  int frame_count() const { return static_cast<int>(recording_.frames.size()); }
  const Camera& camera() const { return camera_; }
  void set_camera(const Camera& camera) { camera_ = camera; }

  /// Frame `index` (0: after reset); throws std::out_of_range for another index.
  Image frame(int index);
  /// `keyframes` frames spread over the episode (first and last included), side by side.
  Image contact_sheet(int keyframes, const ContactSheetLayout& layout = {});

 private:
  const EpisodeRecording& recording_;
  Renderer renderer_;
  std::vector<ShadedMesh> meshes_;  // (objects)
  Camera camera_;
};

}  // namespace eval
