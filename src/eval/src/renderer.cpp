#include "eval/renderer.hpp"

#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h.
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace eval {

Camera Camera::from(const assistive_sim::SceneCamera& suggestion) {
  Camera camera;
  camera.eye = suggestion.eye;
  camera.target = suggestion.target;
  camera.up = suggestion.up;
  camera.vertical_fov_deg = suggestion.vertical_fov_deg;
  return camera;
}

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double f = 1.0 / std::tan(0.5 * vertical_fov_deg * M_PI / 180.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();  // gluPerspective
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1;
  return p;
}

bool Camera::project(const Eigen::Vector3d& p, int width, int height,
                     Eigen::Vector2d& pixel) const {
  const Eigen::Vector4d clip = projection_matrix(static_cast<double>(width) / height) *
                               view_matrix() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (clip.w() <= 0) return false;
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  pixel = Eigen::Vector2d(0.5 * (ndc_x + 1) * width, 0.5 * (1 - ndc_y) * height);
  return true;
}

ShadedMesh ShadedMesh::from(const assistive_sim::TriangleMesh& mesh) {
  ShadedMesh out;
  out.positions.reserve(mesh.triangles.size() * 9);
  out.normals.reserve(mesh.triangles.size() * 9);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices.at(t[0]), b = mesh.vertices.at(t[1]),
                          c = mesh.vertices.at(t[2]);
    Eigen::Vector3f normal = (b - a).cross(c - a);
    const float length = normal.norm();
    if (!(length > 0)) continue;  // degenerate
    normal /= length;
    for (const Eigen::Vector3f* v : {&a, &b, &c}) {
      out.positions.insert(out.positions.end(), v->data(), v->data() + 3);
      out.normals.insert(out.normals.end(), normal.data(), normal.data() + 3);
    }
  }
  return out;
}

Eigen::Vector3f category_colour(const std::string& category) {
  if (category == "robot") return {0.55f, 0.62f, 0.78f};
  if (category == "tool") return {0.95f, 0.55f, 0.15f};
  if (category == "human") return {0.93f, 0.73f, 0.58f};
  if (category == "furniture") return {0.45f, 0.36f, 0.30f};
  if (category == "bowl") return {0.80f, 0.80f, 0.85f};
  if (category == "food") return {0.20f, 0.75f, 0.25f};
  if (category == "ground") return {0.72f, 0.72f, 0.70f};
  if (category == "mouth") return {0.90f, 0.10f, 0.10f};
  if (category == "target") return {0.15f, 0.45f, 0.95f};
  if (category == "cleaned") return {0.10f, 0.80f, 0.30f};
  if (category == "water") return {0.20f, 0.50f, 0.95f};
  const std::size_t h = std::hash<std::string>{}(category);
  return {0.35f + 0.3f * ((h & 0xff) / 255.0f), 0.45f + 0.3f * (((h >> 8) & 0xff) / 255.0f),
          0.55f + 0.3f * (((h >> 16) & 0xff) / 255.0f)};
}

Rgb to_rgb(const Eigen::Vector3f& colour) {
  const auto channel = [](float v) {
    return static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, v))));
  };
  return Rgb{channel(colour.x()), channel(colour.y()), channel(colour.z())};
}

struct Renderer::Context {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // RGBA, bottom row first
};

Renderer::Renderer(const RenderOptions& options) : options_(options), context_(new Context) {
  if (options.width < 1 || options.height < 1 || options.width > 8192 || options.height > 8192) {
    throw std::invalid_argument("Renderer: width and height must be in 1 .. 8192 (got " +
                                std::to_string(options.width) + " x " +
                                std::to_string(options.height) + ")");
  }
  context_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_->context == nullptr) {
    throw std::runtime_error("Renderer: OSMesaCreateContextExt failed (is libosmesa6 installed?)");
  }
  context_->buffer.resize(static_cast<std::size_t>(options.width) * options.height * 4);
  btSphereShape sphere(1.0);
  unit_sphere_ = ShadedMesh::from(assistive_sim::shape_mesh(sphere, 16));
}

Renderer::~Renderer() {
  if (context_->context != nullptr) OSMesaDestroyContext(context_->context);
}

Image Renderer::render(const std::vector<DrawItem>& items, const Camera& camera) {
  const int w = options_.width, h = options_.height;
  if (!OSMesaMakeCurrent(context_->context, context_->buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
  }
  glViewport(0, 0, w, h);
  glClearColor(options_.background.x(), options_.background.y(), options_.background.z(), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d projection = camera.projection_matrix(static_cast<double>(w) / h);
  glLoadMatrixd(projection.data());  // Eigen is column-major, as OpenGL
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (options_.lighting) {
    // A head light from above the camera's shoulder: direction in eye coordinates.
    const GLfloat direction[] = {0.3f, 0.6f, 1.0f, 0.0f};
    const GLfloat diffuse[] = {0.75f, 0.75f, 0.75f, 1.0f};
    const GLfloat ambient[] = {0.35f, 0.35f, 0.35f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_NORMALIZE);
  } else {
    glDisable(GL_LIGHTING);
  }
  const Eigen::Matrix4d view = camera.view_matrix();
  glLoadMatrixd(view.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const DrawItem& item : items) {
    if (item.mesh == nullptr || item.mesh->corners() == 0) continue;
    const Rgb c = to_rgb(item.colour);
    glColor3ub(c.r, c.g, c.b);
    glPushMatrix();
    const Eigen::Matrix4d model = item.pose.matrix();
    glMultMatrixd(model.data());
    if (item.scale != 1.0) glScaled(item.scale, item.scale, item.scale);
    glVertexPointer(3, GL_FLOAT, 0, item.mesh->positions.data());
    glNormalPointer(GL_FLOAT, 0, item.mesh->normals.data());
    glDrawArrays(GL_TRIANGLES, 0, item.mesh->corners());
    glPopMatrix();
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glFinish();
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = context_->buffer.data() + static_cast<std::size_t>(h - 1 - y) * w * 4;
    for (int x = 0; x < w; ++x) image.set(x, y, Rgb{row[4 * x], row[4 * x + 1], row[4 * x + 2]});
  }
  return image;
}

}  // namespace eval
