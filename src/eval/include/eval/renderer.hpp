#pragma once
// Headless rendering of a scene to an Image: offscreen OpenGL through Mesa's OSMesa (software,
// no display), flat-shaded triangles under one directional light plus ambient, a pinhole camera.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "assistive_sim/scene_view.hpp"
#include "eval/image.hpp"

namespace eval {

/// A pinhole camera; pixel coordinates run right (x) and down (y) from the top-left corner.
struct Camera {
  Eigen::Vector3d eye{2, -2, 2};
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double vertical_fov_deg = 45.0;
  double near_plane = 0.05, far_plane = 50.0;  // m

  static Camera from(const assistive_sim::SceneCamera& suggestion);
  Eigen::Matrix4d view_matrix() const;                     // world -> camera (OpenGL)
  Eigen::Matrix4d projection_matrix(double aspect) const;  // camera -> clip (OpenGL)
  /// Pixel position of world point `p` in a width x height image (centre of pixel (i, j) is
  /// (i + 0.5, j + 0.5)); returns false if `p` is behind the camera.
  bool project(const Eigen::Vector3d& p, int width, int height, Eigen::Vector2d& pixel) const;
};

/// A mesh ready to draw: one position and one (face) normal per triangle corner.
struct ShadedMesh {
  static ShadedMesh from(const assistive_sim::TriangleMesh& mesh);
  std::vector<float> positions;  // (3 * corners)
  std::vector<float> normals;    // (3 * corners)
  int corners() const { return static_cast<int>(positions.size() / 3); }
};

/// One mesh placed in the world with a colour (linear 0..1 RGB).
struct DrawItem {
  const ShadedMesh* mesh = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double scale = 1.0;  // uniform, about the mesh frame's origin
  Eigen::Vector3f colour{0.5f, 0.5f, 0.5f};
};

struct RenderOptions {
  int width = 640, height = 480;
  bool lighting = true;  // false: every item in its exact colour (label images for tests)
  Eigen::Vector3f background{0.93f, 0.94f, 0.96f};
};

/// The colour of a scene category ("robot", "tool", "human", "furniture", "food", "ground",
/// markers "mouth", "target", "cleaned", ...); other names get a stable grey-blue from their hash.
Eigen::Vector3f category_colour(const std::string& category);
/// The 8-bit colour the unlit renderer writes for `colour`.
Rgb to_rgb(const Eigen::Vector3f& colour);

/// An OSMesa context with its own colour and depth buffer. One Renderer is used by one thread
/// at a time; several may exist. Throws std::runtime_error if Mesa cannot create a context.
class Renderer {
 public:
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderOptions& options() const { return options_; }
  Image render(const std::vector<DrawItem>& items, const Camera& camera);
  /// A unit sphere (for markers), owned by the renderer.
  const ShadedMesh& unit_sphere() const { return unit_sphere_; }

 private:
  struct Context;
  RenderOptions options_;
  std::unique_ptr<Context> context_;
  ShadedMesh unit_sphere_;
};

}  // namespace eval
