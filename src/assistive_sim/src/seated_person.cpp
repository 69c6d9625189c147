#include "assistive_sim/seated_person.hpp"

#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>

#include "assistive_sim/observation.hpp"

namespace assistive_sim {

SeatedPerson::SeatedPerson(const HumanRigs& humans) : humans_(humans) {
  for (int s = 0; s < 2; ++s) colliders_[s] = std::make_unique<HumanColliders>(humans.rigs[s]);
}

void SeatedPerson::draw(const std::vector<human_model::ImpairmentKind>& impairments,
                        double tremor_kp, int tremor_sub_steps, std::mt19937_64& rng) {
  sex_ = HumanRigs::draw(rng);
  const HumanRig& human = rig();
  impairment_ = draw_episode_impairment(
      human, impairments,
      std::vector<int>(human_model::kHeadJoints.begin(), human_model::kHeadJoints.end()), rng);
  pose_ = human_model::seated_wheelchair_pose(human.body, impairment_.limits, rng);
  tremor_ = TremorMotion(impairment_, pose_, tremor_kp, tremor_sub_steps);
  iteration_ = 0;
  human.link_poses(pose_, link_poses_);
  follow_pose();
}

void SeatedPerson::control_step(int frame_skip, StaticBody& body,
                                const std::function<void()>& physics_step) {
  tremor_.set_targets(++iteration_);
  for (int s = 0; s < frame_skip; ++s) {
    move_trembling_person(tremor_, rig(), pose_, link_poses_, body);
    physics_step();
  }
  if (tremor_.active()) follow_pose();
}

void SeatedPerson::follow_pose() {
  const HumanRig& human = rig();
  colliders_[sex_]->fcl.set_link_poses(link_poses_);
  head_ = link_poses_[human.link_of[human_model::link::kHead]];
  mouth_ = human.landmark(human_model::Landmark::kMouth, link_poses_);
}

void observe_seated_person_task(const RobotRig& rig, const MultiBodyInstance& robot,
                                const SeatedPerson& person, double tool_force,
                                Eigen::VectorXd& observation) {
  observation.resize(25);
  const Eigen::Isometry3d to_robot = rig.base.inverse();
  const Eigen::Isometry3d tool = to_robot * robot.link_pose(rig.tool_link);
  write_pose(tool, observation, 0);
  observation.segment<3>(7) = tool.translation() - to_robot * person.mouth();
  for (int a = 0; a < 7; ++a) {
    observation[10 + a] = wrap_angle(robot.joint_position(rig.arm_joints[a]));
  }
  write_pose(to_robot * person.head(), observation, 17);
  observation[24] = tool_force;
}

}  // namespace assistive_sim
