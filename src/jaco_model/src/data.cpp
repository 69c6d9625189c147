#include "jaco_model/data.hpp"

namespace jaco_model {

Data::Data(const Model& model)
    : link_poses(model.links.size(), Eigen::Isometry3d::Identity()),
      frame_poses(model.frames.size(), Eigen::Isometry3d::Identity()),
      q(Eigen::VectorXd::Zero(model.nq)),
      jacobian(Matrix6Xd::Zero(6, model.nq)) {}

bool Data::fits(const Model& model) const {
  return link_poses.size() == model.links.size() && frame_poses.size() == model.frames.size() &&
         q.size() == model.nq && jacobian.cols() == model.nq;
}

}  // namespace jaco_model
