#include "kinematic_chain.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace jaco_model {

KinematicChain::KinematicChain(const Model& model, int frame)
    : placement_(model.frames[frame].placement) {
  std::vector<int> joint_ids;
  for (int joint = model.links[model.frames[frame].link].parent_joint; joint >= 0;
       joint = model.links[model.joints[joint].parent_link].parent_joint)
    joint_ids.push_back(joint);
  std::reverse(joint_ids.begin(), joint_ids.end());
  for (int id : joint_ids) {
    const Joint& joint = model.joints[id];
    const int chain_index = joint.q_index >= 0 ? static_cast<int>(q_indices_.size()) : -1;
    if (joint.q_index >= 0) q_indices_.push_back(joint.q_index);
    steps_.push_back({joint.origin, joint.axis, chain_index});
  }
  if (dof() > kMaxChainDof)
    throw std::invalid_argument("frame '" + model.frames[frame].name + "' of model '" + model.name +
                                "' is moved by " + std::to_string(dof()) +
                                " joints; the solver supports up to " +
                                std::to_string(kMaxChainDof));
}

void KinematicChain::evaluate(const ChainVector& angles, Eigen::Isometry3d& pose,
                              ChainJacobian& jacobian) const {
  Eigen::Matrix<double, 3, kMaxChainDof> axes;
  Eigen::Matrix<double, 3, kMaxChainDof> origins;
  pose.setIdentity();
  for (const Step& step : steps_) {
    pose = pose * step.origin;
    if (step.chain_index < 0) continue;
    axes.col(step.chain_index) = pose.linear() * step.axis;
    origins.col(step.chain_index) = pose.translation();
    pose.rotate(Eigen::AngleAxisd(angles[step.chain_index], step.axis));
  }
  pose = pose * placement_;
  jacobian.resize(6, dof());
  for (int i = 0; i < dof(); ++i) {
    jacobian.col(i).head<3>() = axes.col(i).cross(pose.translation() - origins.col(i));
    jacobian.col(i).tail<3>() = axes.col(i);
  }
}

ChainVector KinematicChain::gather(const Eigen::VectorXd& q) const {
  ChainVector angles(dof());
  for (int i = 0; i < dof(); ++i) angles[i] = q[q_indices_[i]];
  return angles;
}

}  // namespace jaco_model
