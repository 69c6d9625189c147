#pragma once
// The person's impairment in a task (assistive_gym.md §1.6, §3.4): drawn at reset from the task's
// choices (Assistive Gym's human_impairment='random' by default), the joint limits it implies,
// and the tremor's motion of the task's controllable joints. human_model draws the numbers and
// gives the square-wave targets; this file turns them into joint angles of a person that is
// otherwise posed and static.
//
// The tremor in Assistive Gym keeps the mass of the controllable joints and drives them with
// PyBullet's position motor (gain kp, no gravity on the person). Here those joints are moved
// kinematically by the motor's unloaded response instead: every internal physics sub-step closes
// the fraction kp of the error to the target (v = kp (q* - q) / dt, §1.3), so one World::step of
// n sub-steps closes 1 - (1 - kp)^n of it. The joints are not pushed back by contacts.
#include <human_model/impairment.hpp>
#include <human_model/joint_limits.hpp>
#include <human_model/kinematics.hpp>
#include <random>
#include <vector>

#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/static_body.hpp"

namespace assistive_sim {

/// Assistive Gym's 'random': none, limits, weakness or tremor, each with probability 1/4.
std::vector<human_model::ImpairmentKind> all_impairments();

/// One episode's impairment and the joint limits the person is posed within.
struct EpisodeImpairment {
  human_model::Impairment impairment;
  human_model::JointLimits limits;  // rig.limits scaled by impairment.limit_scale
};

/// Draws the impairment from `choices` (one draw of the kind, then its numbers, as human.py)
/// with one tremor amplitude per entry of `controllable_joints`.
EpisodeImpairment draw_episode_impairment(const HumanRig& rig,
                                          const std::vector<human_model::ImpairmentKind>& choices,
                                          const std::vector<int>& controllable_joints,
                                          std::mt19937_64& rng);

/// The tremor of an otherwise static person: its joints follow the motor toward
/// rest +- amplitude (human_model::tremor_targets), clamped to the limits as PyBullet clamps
/// motor targets and enforce_joint_limits clamps the joints.
class TremorMotion {
 public:
  TremorMotion() = default;
  /// `rest` is the pose at reset (its tremor joints are the targets the tremor oscillates
  /// about); `kp` the motor gain per internal sub-step, `sub_steps` those per World::step.
  /// Throws std::invalid_argument unless 0 <= kp <= 1 and sub_steps >= 1.
  TremorMotion(const EpisodeImpairment& impairment, const human_model::Configuration& rest,
               double kp, int sub_steps);

  /// True for the tremor impairment with a nonzero amplitude: the pose then changes.
  bool active() const { return active_; }
  /// Sets the targets of control step `iteration` (1 for the first step after reset).
  void set_targets(long iteration);
  /// Moves the tremor joints of `pose` by one World::step of the motor toward the targets.
  void advance(human_model::Configuration& pose) const;

 private:
  human_model::Impairment impairment_;
  human_model::JointLimits limits_;
  Eigen::VectorXd rest_;     // (tremor joints) rad
  Eigen::VectorXd targets_;  // (tremor joints) rad, clamped
  double closing_ = 0.0;     // fraction of the error closed per World::step
  bool active_ = false;
};

/// One World::step of the tremor on a static person (Feeding, Drinking, Bed Bathing): advances
/// `pose`, recomputes `link_poses` and moves the colliders of `body` there. No-op unless active.
void move_trembling_person(const TremorMotion& tremor, const HumanRig& rig,
                           human_model::Configuration& pose,
                           std::vector<Eigen::Isometry3d>& link_poses, StaticBody& body);

}  // namespace assistive_sim
