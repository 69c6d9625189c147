#include "eval/episode_recording.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "eval/atomic_file.hpp"

namespace eval {

namespace {

constexpr const char* kFormat = "assistive_distill.episode_recording/1";

using nlohmann::json;

json pose_json(const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = pose.translation();
  return json::array({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
}

Eigen::Isometry3d pose_from(const json& value) {
  if (!value.is_array() || value.size() != 7) {
    throw std::invalid_argument("expected a pose [x, y, z, qw, qx, qy, qz]");
  }
  std::array<double, 7> v{};
  for (int i = 0; i < 7; ++i) v[i] = value[i].get<double>();
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (std::abs(q.norm() - 1) > 1e-6) throw std::invalid_argument("pose quaternion not unit");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return pose;
}

json vector_json(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

Eigen::Vector3d vector_from(const json& value) {
  if (!value.is_array() || value.size() != 3) throw std::invalid_argument("expected [x, y, z]");
  return Eigen::Vector3d(value[0].get<double>(), value[1].get<double>(), value[2].get<double>());
}

// Vertices are float in memory; micrometre-rounded doubles keep the text short.
double micrometres(float v) {
  return std::round(static_cast<double>(v) * 1e6) / 1e6;
}

}  // namespace

SceneRecorder::SceneRecorder(std::string task, std::string policy, std::uint64_t seed) {
  recording_.task = std::move(task);
  recording_.policy = std::move(policy);
  recording_.seed = seed;
}

void SceneRecorder::capture(const assistive_sim::SceneView& view) {
  const std::vector<assistive_sim::SceneObject> objects = assistive_sim::scene_objects(view);
  if (recording_.frames.empty()) recording_.camera = view.camera;
  RecordedFrame frame;
  frame.poses.assign(recording_.objects.size(), Eigen::Isometry3d::Identity());
  frame.visible.assign(recording_.objects.size(), false);
  for (const assistive_sim::SceneObject& object : objects) {
    auto found = std::find(colliders_.begin(), colliders_.end(), object.collider);
    std::size_t index = found - colliders_.begin();
    if (found == colliders_.end()) {
      colliders_.push_back(object.collider);
      recording_.objects.push_back({object.category, object.entity, object.link,
                                    assistive_sim::collider_mesh(*object.collider)});
      for (RecordedFrame& earlier : recording_.frames) {
        earlier.poses.push_back(object.pose);
        earlier.visible.push_back(false);
      }
      frame.poses.push_back(object.pose);
      frame.visible.push_back(false);
    }
    frame.poses[index] = object.pose;
    frame.visible[index] = true;
  }
  frame.markers = view.markers;
  recording_.frames.push_back(std::move(frame));
}

EpisodeMetrics record_episode(Environment& environment, Policy& policy, std::uint64_t seed,
                              const EpisodeRequest& request, const std::string& task,
                              const std::string& policy_name, EpisodeRecording& recording) {
  SceneRecorder recorder(task, policy_name, seed);
  const EpisodeMetrics metrics = run_episode(environment, policy, seed, request, [&](int) {
    const assistive_sim::SceneView view = environment.scene_view();
    if (view.world == nullptr) {
      throw std::invalid_argument("record_episode: the environment of task '" + task +
                                  "' does not render (Task::scene_view has no world)");
    }
    recorder.capture(view);
  });
  recording = recorder.take();
  recording.success = metrics.success;
  return metrics;
}

std::string recording_json(const EpisodeRecording& recording) {
  json root;
  root["format"] = kFormat;
  root["task"] = recording.task;
  root["policy"] = recording.policy;
  root["seed"] = recording.seed;
  root["success"] = recording.success;
  root["frames"] = recording.frames.size();
  const assistive_sim::SceneCamera& c = recording.camera;
  root["camera"] = {{"set", c.set},
                    {"eye", vector_json(c.eye)},
                    {"target", vector_json(c.target)},
                    {"up", vector_json(c.up)},
                    {"vertical_fov_deg", c.vertical_fov_deg}};
  json objects = json::array();
  for (std::size_t i = 0; i < recording.objects.size(); ++i) {
    const RecordedObject& object = recording.objects[i];
    json entry = {{"category", object.category}, {"entity", object.entity}, {"link", object.link}};
    json vertices = json::array(), triangles = json::array();
    for (const Eigen::Vector3f& v : object.mesh.vertices) {
      for (int k = 0; k < 3; ++k) vertices.push_back(micrometres(v[k]));
    }
    for (const Eigen::Vector3i& t : object.mesh.triangles) {
      for (int k = 0; k < 3; ++k) triangles.push_back(t[k]);
    }
    entry["vertices"] = std::move(vertices);
    entry["triangles"] = std::move(triangles);
    bool fixed = true;
    for (const RecordedFrame& frame : recording.frames) {
      fixed = fixed && frame.visible[i] &&
              frame.poses[i].matrix() == recording.frames.front().poses[i].matrix();
    }
    if (fixed && !recording.frames.empty()) {
      entry["pose"] = pose_json(recording.frames.front().poses[i]);
    } else {
      json poses = json::array();
      for (const RecordedFrame& frame : recording.frames) {
        poses.push_back(frame.visible[i] ? pose_json(frame.poses[i]) : json(nullptr));
      }
      entry["poses"] = std::move(poses);
    }
    objects.push_back(std::move(entry));
  }
  root["objects"] = std::move(objects);
  json markers = json::array();
  for (const RecordedFrame& frame : recording.frames) {
    json list = json::array();
    for (const assistive_sim::SceneMarker& m : frame.markers) {
      list.push_back(
          {{"name", m.name}, {"position", vector_json(m.position)}, {"radius", m.radius}});
    }
    markers.push_back(std::move(list));
  }
  root["markers"] = std::move(markers);
  return root.dump() + "\n";
}

EpisodeRecording parse_recording_json(const std::string& text, const std::string& source) {
  EpisodeRecording recording;
  std::string field = "(document)";
  try {
    const json root = json::parse(text);
    field = "format";
    if (root.at("format").get<std::string>() != kFormat) {
      throw std::invalid_argument(std::string("expected \"") + kFormat + "\"");
    }
    field = "task";
    recording.task = root.at("task").get<std::string>();
    field = "policy";
    recording.policy = root.at("policy").get<std::string>();
    field = "seed";
    recording.seed = root.at("seed").get<std::uint64_t>();
    field = "success";
    recording.success = root.at("success").get<bool>();
    field = "frames";
    const long long frames = root.at("frames").get<long long>();
    if (frames < 0) throw std::invalid_argument("must be >= 0");
    recording.frames.resize(static_cast<std::size_t>(frames));
    field = "camera";
    const json& camera = root.at("camera");
    recording.camera.set = camera.at("set").get<bool>();
    recording.camera.eye = vector_from(camera.at("eye"));
    recording.camera.target = vector_from(camera.at("target"));
    recording.camera.up = vector_from(camera.at("up"));
    recording.camera.vertical_fov_deg = camera.at("vertical_fov_deg").get<double>();
    const json& objects = root.at("objects");
    for (std::size_t i = 0; i < objects.size(); ++i) {
      field = "objects[" + std::to_string(i) + "]";
      const json& entry = objects[i];
      RecordedObject object;
      object.category = entry.at("category").get<std::string>();
      object.entity = entry.at("entity").get<int>();
      object.link = entry.at("link").get<int>();
      const json& vertices = entry.at("vertices");
      const json& triangles = entry.at("triangles");
      if (vertices.size() % 3 != 0 || triangles.size() % 3 != 0) {
        throw std::invalid_argument("vertices and triangles need 3 numbers each");
      }
      for (std::size_t k = 0; k < vertices.size(); k += 3) {
        object.mesh.vertices.emplace_back(vertices[k].get<float>(), vertices[k + 1].get<float>(),
                                          vertices[k + 2].get<float>());
      }
      const int vertex_count = static_cast<int>(object.mesh.vertices.size());
      for (std::size_t k = 0; k < triangles.size(); k += 3) {
        Eigen::Vector3i t(triangles[k].get<int>(), triangles[k + 1].get<int>(),
                          triangles[k + 2].get<int>());
        if (t.minCoeff() < 0 || t.maxCoeff() >= vertex_count) {
          throw std::invalid_argument("triangle index out of range 0 .. " +
                                      std::to_string(vertex_count - 1));
        }
        object.mesh.triangles.push_back(t);
      }
      if (entry.contains("pose")) {
        const Eigen::Isometry3d pose = pose_from(entry.at("pose"));
        for (RecordedFrame& frame : recording.frames) {
          frame.poses.push_back(pose);
          frame.visible.push_back(true);
        }
      } else {
        const json& poses = entry.at("poses");
        if (poses.size() != recording.frames.size()) {
          throw std::invalid_argument("poses has " + std::to_string(poses.size()) +
                                      " entries, expected " + std::to_string(frames));
        }
        for (std::size_t f = 0; f < poses.size(); ++f) {
          const bool visible = !poses[f].is_null();
          recording.frames[f].poses.push_back(visible ? pose_from(poses[f])
                                                      : Eigen::Isometry3d::Identity());
          recording.frames[f].visible.push_back(visible);
        }
      }
      recording.objects.push_back(std::move(object));
    }
    field = "markers";
    const json& markers = root.at("markers");
    if (markers.size() != recording.frames.size()) {
      throw std::invalid_argument("has " + std::to_string(markers.size()) + " frames, expected " +
                                  std::to_string(frames));
    }
    for (std::size_t f = 0; f < markers.size(); ++f) {
      for (const json& m : markers[f]) {
        recording.frames[f].markers.push_back({m.at("name").get<std::string>(),
                                               vector_from(m.at("position")),
                                               m.at("radius").get<double>()});
      }
    }
  } catch (const json::exception& e) {
    throw std::invalid_argument(source + ": " + field + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + field + ": " + e.what());
  }
  return recording;
}

std::string policy_slug(const std::string& policy_name) {
  std::string slug;
  bool pending_dash = false;
  for (const char c : policy_name) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      if (pending_dash && !slug.empty()) slug += '-';
      pending_dash = false;
      slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      pending_dash = true;
    }
  }
  return slug;
}

std::filesystem::path recording_path(const std::filesystem::path& run, const std::string& slug,
                                     int episode) {
  return run / "eval" / "recordings" / (slug + "_episode_" + std::to_string(episode) + ".json");
}

void write_recording(const std::filesystem::path& path, const EpisodeRecording& recording) {
  write_file_atomically(path, recording_json(recording));
}

EpisodeRecording read_recording(const std::filesystem::path& path) {
  return parse_recording_json(read_whole_file(path), path.string());
}

}  // namespace eval
