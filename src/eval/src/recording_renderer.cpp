#include "eval/recording_renderer.hpp"

#include <cmath>
#include <stdexcept>

namespace eval {

namespace {

bool frames_person(const std::string& category) {
  return category == "robot" || category == "tool" || category == "human";
}

}  // namespace

Eigen::Vector3d object_centre(const EpisodeRecording& recording, int index, int frame) {
  const RecordedObject& object = recording.objects.at(index);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& v : object.mesh.vertices) sum += v.cast<double>();
  if (!object.mesh.vertices.empty()) sum /= static_cast<double>(object.mesh.vertices.size());
  return recording.frames.at(frame).poses.at(index) * sum;
}

Camera framing_camera(const EpisodeRecording& recording, double aspect) {
  Camera camera;
  if (recording.frames.empty()) return camera;
  const RecordedFrame& first = recording.frames.front();
  bool any_person = false;
  for (const RecordedObject& object : recording.objects)
    any_person |= frames_person(object.category);
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < recording.objects.size(); ++i) {
    const RecordedObject& object = recording.objects[i];
    if (!first.visible[i] || (any_person && !frames_person(object.category))) continue;
    for (const Eigen::Vector3f& v : object.mesh.vertices)
      box.extend(first.poses[i] * v.cast<double>());
  }
  if (box.isEmpty()) return camera;
  const Eigen::Vector3d centre = box.center();
  const double radius = 0.5 * box.diagonal().norm();
  // From the front-right, above: azimuth -50 deg from +x, elevation 30 deg.
  const double azimuth = -50.0 * M_PI / 180, elevation = 30.0 * M_PI / 180;
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth),
                                  std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const double half_fov = 0.5 * camera.vertical_fov_deg * M_PI / 180;
  const double half_fov_limiting = std::min(half_fov, std::atan(std::tan(half_fov) * aspect));
  camera.target = centre;
  camera.eye = centre + direction * (radius / std::sin(half_fov_limiting));
  return camera;
}

Camera recording_camera(const EpisodeRecording& recording, double aspect) {
  return recording.camera.set ? Camera::from(recording.camera) : framing_camera(recording, aspect);
}

RecordingRenderer::RecordingRenderer(const EpisodeRecording& recording,
                                     const RenderOptions& options)
    : recording_(recording), renderer_(options) {
  meshes_.reserve(recording.objects.size());
  for (const RecordedObject& object : recording.objects) {
    meshes_.push_back(ShadedMesh::from(object.mesh));
  }
  camera_ = recording_camera(recording, static_cast<double>(options.width) / options.height);
}

Image RecordingRenderer::frame(int index) {
  if (index < 0 || index >= frame_count()) {
    throw std::out_of_range("RecordingRenderer: frame " + std::to_string(index) +
                            " out of range 0 .. " + std::to_string(frame_count() - 1));
  }
  const RecordedFrame& frame = recording_.frames[index];
  std::vector<DrawItem> items;
  items.reserve(meshes_.size() + frame.markers.size());
  for (std::size_t i = 0; i < meshes_.size(); ++i) {
    if (!frame.visible[i]) continue;
    items.push_back(
        {&meshes_[i], frame.poses[i], 1.0, category_colour(recording_.objects[i].category)});
  }
  for (const assistive_sim::SceneMarker& marker : frame.markers) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = marker.position;
    items.push_back({&renderer_.unit_sphere(), pose, marker.radius, category_colour(marker.name)});
  }
  return renderer_.render(items, camera_);
}

Image RecordingRenderer::contact_sheet(int keyframes, const ContactSheetLayout& layout) {
  if (frame_count() == 0) throw std::invalid_argument("contact_sheet: the recording has no frames");
  std::vector<Image> frames;
  for (int step : keyframe_steps(frame_count() - 1, keyframes)) frames.push_back(frame(step));
  return eval::contact_sheet(frames, layout);
}

}  // namespace eval
