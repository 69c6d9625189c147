#pragma once
// Impairments of the person (reference sections 1.6 and 3.4): the data drawn once per episode
// and the rule that turns a tremor into motor targets each control step.
#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

namespace human_model {

enum class ImpairmentKind { kNone, kLimits, kWeakness, kTremor };
const char* to_string(ImpairmentKind kind);
/// Parses "none", "limits", "weakness" or "tremor"; throws std::invalid_argument naming `field`.
ImpairmentKind parse_impairment_kind(const std::string& text,
                                     const std::string& field = "impairment");

struct ImpairmentRequest {
  /// Kinds to draw from uniformly. Assistive Gym's 'random' is all four (Feeding, Drinking,
  /// BedBathing); 'no_tremor' is the first three (ArmManipulation); one entry fixes the kind.
  std::vector<ImpairmentKind> choices = {ImpairmentKind::kNone, ImpairmentKind::kLimits,
                                         ImpairmentKind::kWeakness, ImpairmentKind::kTremor};
  /// The task's controllable human joints (kHeadJoints for Feeding/Drinking, kRightArmJoints for
  /// the bed tasks); the tremor has one amplitude per entry.
  std::vector<int> controllable_joints;
};

struct Impairment {
  ImpairmentKind kind = ImpairmentKind::kNone;
  double limit_scale = 1.0;           // U(0.5, 1) for kLimits (human.py), else 1
  double strength = 1.0;              // U(0.25, 1) for kWeakness (human.py), else 1
  std::vector<int> tremor_joints;     // = request.controllable_joints
  Eigen::VectorXd tremor_amplitudes;  // (tremor_joints.size()) rad: U(+-20 deg) when the head
                                      // (joint 23) is controllable, else U(+-10 deg); 0 unless
                                      // kTremor
};

/// Draws the kind, then only the numbers that kind needs, in that order (as human.py).
/// Throws std::invalid_argument on an empty `choices` or a joint index outside [0, 42).
Impairment draw_impairment(const ImpairmentRequest& request, std::mt19937_64& rng);

/// The tremor rule of env.py take_step: motor targets for the tremor joints at control step
/// `iteration` (1 for the first step() after reset, as Assistive Gym counts) are
/// rest_targets + amplitudes when `iteration` is even and rest_targets - amplitudes when odd.
/// `rest_targets` has one entry per tremor joint (the pose held at reset); checks sizes.
Eigen::VectorXd tremor_targets(const Impairment& impairment, const Eigen::VectorXd& rest_targets,
                               long iteration);

}  // namespace human_model
