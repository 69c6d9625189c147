#include "jaco_model/jacobian.hpp"

#include "jaco_model/forward_kinematics.hpp"

namespace jaco_model {

const Matrix6Xd& frame_jacobian(const Model& model, Data& data, const Eigen::VectorXd& q,
                                int frame) {
  model.check_frame(frame, "frame_jacobian");
  forward_kinematics(model, data, q);
  const Eigen::Vector3d point = data.frame_poses[frame].translation();
  data.jacobian.setZero();
  for (int joint_id : model.links[model.frames[frame].link].support) {
    const Joint& joint = model.joints[joint_id];
    const Eigen::Isometry3d joint_frame = data.link_poses[joint.parent_link] * joint.origin;
    const Eigen::Vector3d axis = joint_frame.linear() * joint.axis;
    data.jacobian.col(joint.q_index) << axis.cross(point - joint_frame.translation()), axis;
  }
  return data.jacobian;
}

}  // namespace jaco_model
