#pragma once
// The person of the wheelchair tasks (Feeding, Drinking; assistive_gym.md §2.1-2.2): the
// colliders of both sexes, built once per env, and the episode's person drawn at reset as
// feeding.py and drinking.py draw it (sex, impairment, seated pose with the head in U(+-30 deg)),
// whose tremor, if drawn, drives the head every control step.
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/impairment.hpp"
#include "assistive_sim/multibody_instance.hpp"
#include "assistive_sim/robot_rig.hpp"
#include "assistive_sim/static_body.hpp"

namespace assistive_sim {

class SeatedPerson {
 public:
  /// `humans` must outlive the person.
  explicit SeatedPerson(const HumanRigs& humans);

  /// Draws the episode's person from `rng` (sex, then the impairment with the head joints
  /// controllable, then the pose) and poses its FCL colliders. The tremor closes `tremor_kp` of
  /// its error per internal physics sub-step, `tremor_sub_steps` of them per World::step.
  void draw(const std::vector<human_model::ImpairmentKind>& impairments, double tremor_kp,
            int tremor_sub_steps, std::mt19937_64& rng);

  /// One control step: the tremor's targets for it, then `frame_skip` times the trembling person
  /// moves (with the colliders of `body`) and `physics_step` runs; with a tremor the FCL
  /// colliders, head and mouth follow (env.py update_targets).
  void control_step(int frame_skip, StaticBody& body, const std::function<void()>& physics_step);

  int sex() const { return sex_; }  // index into HumanRigs::rigs
  const HumanRig& rig() const { return humans_.rigs[sex_]; }
  /// The drawn person's Bullet shapes (for its StaticBody) and FCL body (posed).
  const HumanColliders& colliders() const { return *colliders_[sex_]; }
  const EpisodeImpairment& impairment() const { return impairment_; }
  const std::vector<Eigen::Isometry3d>& link_poses() const { return link_poses_; }  // world
  const Eigen::Isometry3d& head() const { return head_; }                           // world
  const Eigen::Vector3d& mouth() const { return mouth_; }                           // world

 private:
  void follow_pose();

  const HumanRigs& humans_;
  std::unique_ptr<HumanColliders> colliders_[2];
  int sex_ = 0;
  EpisodeImpairment impairment_;
  TremorMotion tremor_;
  human_model::Configuration pose_;
  long iteration_ = 0;  // control steps since the draw
  std::vector<Eigen::Isometry3d> link_poses_;
  Eigen::Isometry3d head_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d mouth_ = Eigen::Vector3d::Zero();
};

/// Writes the 25-d robot observation of Feeding and Drinking (assistive_gym.md §1.5) in the
/// robot base frame: the tool pose (7), tool minus mouth (3), the arm joints wrapped (7), the
/// head pose (7) and the tool's force on the person (1).
void observe_seated_person_task(const RobotRig& rig, const MultiBodyInstance& robot,
                                const SeatedPerson& person, double tool_force,
                                Eigen::VectorXd& observation);

}  // namespace assistive_sim
