#pragma once
// How each task places and poses the person (reference sections 2.1-2.4), with the seeded
// perturbations of the original. Every angle is clamped to the given (possibly scaled) limits,
// as PyBullet's set_joint_angles does.
#include <Eigen/Core>
#include <random>

#include "human_model/joint_limits.hpp"
#include "human_model/kinematics.hpp"

namespace human_model {

/// Base (chest) positions of the bed tasks; orientation Euler (-pi/2, 0, 0), supine, head to +y.
const Eigen::Vector3d& bed_bathing_base_position();       // (-0.15, 0.2, 0.95)
const Eigen::Vector3d& arm_manipulation_base_position();  // (-0.25, 0.2, 0.95)

/// Feeding and Drinking: seated in the wheelchair, chest at (0, 0.03, 0.89) male or
/// (0, 0.03, 0.86) female, facing -y; elbows -90 deg, hips (x) -90 deg, knees 80 deg, head x, y, z
/// each U(-30, 30) deg (drawn in that order); every other joint 0.
Configuration seated_wheelchair_pose(const Body& body, const JointLimits& limits,
                                     std::mt19937_64& rng);

/// BedBathing and ArmManipulation before settling: chest at `base_position`, supine, every
/// revolute joint U(-0.1, 0.1) rad (in joint order). As in bed_bathing.py, these values replace
/// the right shoulder's 30 deg that the task sets just before, so it is not applied.
Configuration supine_bed_pose(const Body& body, const JointLimits& limits,
                              const Eigen::Vector3d& base_position, std::mt19937_64& rng);

/// ArmManipulation after settling: right shoulder x 60 deg, shoulder y -60 deg, elbow 0, the arm
/// then falls under weak motors. Writes those three entries of `q` (clamped).
void raise_right_arm_for_manipulation(const JointLimits& limits, Eigen::VectorXd& q);

}  // namespace human_model
