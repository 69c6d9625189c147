#include "jaco_model/forward_kinematics.hpp"

#include <stdexcept>

namespace jaco_model {

const std::vector<Eigen::Isometry3d>& forward_kinematics(const Model& model, Data& data,
                                                         const Eigen::VectorXd& q) {
  if (!data.fits(model))
    throw std::logic_error("forward_kinematics: data was made for another model than '" +
                           model.name + "'");
  model.check_configuration(q, "forward_kinematics: q");
  data.link_poses[0].setIdentity();
  // Depth-first numbering puts every parent link before its children.
  for (const Joint& joint : model.joints) {
    Eigen::Isometry3d& pose = data.link_poses[joint.child_link];
    pose = data.link_poses[joint.parent_link] * joint.origin;
    if (joint.q_index >= 0) pose.rotate(Eigen::AngleAxisd(q[joint.q_index], joint.axis));
  }
  for (size_t f = 0; f < model.frames.size(); ++f)
    data.frame_poses[f] = data.link_poses[model.frames[f].link] * model.frames[f].placement;
  data.q = q;
  data.kinematics_valid = true;
  return data.link_poses;
}

const Eigen::Isometry3d& frame_pose(const Model& model, const Data& data, int frame) {
  model.check_frame(frame, "frame_pose");
  if (!data.kinematics_valid || !data.fits(model))
    throw std::logic_error("frame_pose: forward_kinematics has not run on this data for model '" +
                           model.name + "'");
  return data.frame_poses[frame];
}

}  // namespace jaco_model
