#pragma once
// The joints from the root to one frame, flattened for fast repeated pose + Jacobian evaluation
// (the inner loop of solve_ik). Private to the library.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "jaco_model/model.hpp"

namespace jaco_model {

inline constexpr int kMaxChainDof = 32;
using ChainVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainDof, 1>;
using ChainJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChainDof>;

class KinematicChain {
 public:
  /// Throws std::invalid_argument if the frame is moved by more than kMaxChainDof joints.
  KinematicChain(const Model& model, int frame);

  int dof() const { return static_cast<int>(q_indices_.size()); }
  /// q index of chain joint i (root first).
  int q_index(int i) const { return q_indices_[i]; }

  /// Frame pose and its (6, dof) geometric Jacobian (root axes) at chain angles `angles`.
  void evaluate(const ChainVector& angles, Eigen::Isometry3d& pose, ChainJacobian& jacobian) const;

  /// Chain angles taken from a full configuration.
  ChainVector gather(const Eigen::VectorXd& q) const;

 private:
  struct Step {
    Eigen::Isometry3d origin;  // joint origin in its parent link frame
    Eigen::Vector3d axis;      // in the joint frame
    int chain_index;           // -1 for a fixed joint
  };
  std::vector<Step> steps_;  // root first
  std::vector<int> q_indices_;
  Eigen::Isometry3d placement_;  // frame in its link
};

}  // namespace jaco_model
