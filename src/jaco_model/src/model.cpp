#include "jaco_model/model.hpp"

#include <cmath>
#include <stdexcept>

namespace jaco_model {
namespace {

template <typename Named>
int find_by_name(const std::vector<Named>& items, const std::string& name, const Model& model,
                 const char* kind) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const Named& item : items) known += (known.empty() ? "" : ", ") + item.name;
  throw std::invalid_argument(model.source + ": unknown " + kind + " '" + name + "' in model '" +
                              model.name + "'; known: " + known);
}

}  // namespace

int Model::link_id(const std::string& link_name) const {
  return find_by_name(links, link_name, *this, "link");
}

int Model::joint_id(const std::string& joint_name) const {
  return find_by_name(joints, joint_name, *this, "joint");
}

int Model::frame_id(const std::string& frame_name) const {
  return find_by_name(frames, frame_name, *this, "frame");
}

int Model::add_frame(const std::string& frame_name, int link, const Eigen::Isometry3d& placement) {
  for (const Frame& frame : frames)
    if (frame.name == frame_name)
      throw std::invalid_argument(source + ": frame '" + frame_name + "' already exists");
  if (link < 0 || link >= link_count())
    throw std::invalid_argument(source + ": add_frame '" + frame_name + "': link id " +
                                std::to_string(link) + " out of range [0, " +
                                std::to_string(link_count()) + ")");
  frames.push_back({frame_name, link, placement});
  return frame_count() - 1;
}

void Model::check_configuration(const Eigen::VectorXd& q, const char* what) const {
  if (q.size() != nq)
    throw std::invalid_argument(std::string(what) + ": wrong size: expected " + std::to_string(nq) +
                                " (model.nq of '" + name + "'), got " + std::to_string(q.size()));
  if (!q.allFinite())
    throw std::invalid_argument(std::string(what) + ": contains a NaN or infinite entry");
}

void Model::check_frame(int frame, const char* what) const {
  if (frame < 0 || frame >= frame_count())
    throw std::invalid_argument(std::string(what) + ": frame id " + std::to_string(frame) +
                                " out of range [0, " + std::to_string(frame_count()) +
                                ") of model '" + name + "'; hint: use Model::frame_id(name)");
}

}  // namespace jaco_model
