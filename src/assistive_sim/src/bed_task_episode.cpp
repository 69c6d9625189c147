#include "assistive_sim/bed_task_episode.hpp"

#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>

namespace assistive_sim {

SupinePersonDraw draw_supine_person(const HumanRigs& humans,
                                    const std::vector<human_model::ImpairmentKind>& impairments,
                                    const Eigen::Vector3d& base_position, std::mt19937_64& rng) {
  SupinePersonDraw draw;
  draw.sex = HumanRigs::draw(rng);
  const HumanRig& rig = humans.rigs[draw.sex];
  human_model::ImpairmentRequest request;
  request.choices = impairments;
  request.controllable_joints.assign(human_model::kRightArmJoints.begin(),
                                     human_model::kRightArmJoints.end());
  draw.impairment = human_model::draw_impairment(request, rng);
  draw.limits = human_model::scaled_limits(rig.body, draw.impairment.limit_scale);
  draw.pose = human_model::supine_bed_pose(rig.body, draw.limits, base_position, rng);
  return draw;
}

void place_robot_by_the_bed(const RobotRig& rig, jaco_model::Data& data, int candidates,
                            const Eigen::Vector3d& start_position, double start_jitter,
                            std::vector<Eigen::Vector3d> goals, std::mt19937_64& rng,
                            BasePlacementResult& result) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  BasePlacementRequest request;
  request.frame = rig.ik_frame;
  request.q_seed = rig.nominal_kinematics_q();
  request.nominal_position = rig.base.translation();
  request.candidates = candidates;
  request.start_pose = rig.ik_target;
  request.start_pose.translation() = start_position;
  for (int a = 0; a < 3; ++a) request.start_pose.translation()[a] += start_jitter * unit(rng);
  request.goals = std::move(goals);
  request.seed = rng();
  find_base_placement(rig.kinematics, data, request, result);
}

std::unique_ptr<MultiBodyInstance> spawn_placed_robot(World& world, const RobotRig& rig,
                                                      const BulletShapes& shapes,
                                                      const BasePlacementResult& placement,
                                                      const RobotSpawnOptions& tags,
                                                      const RobotGains& gains) {
  Eigen::VectorXd robot_q =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.body.joints.size()));
  rig.kinematics_to_robot(placement.q_start, robot_q);
  RobotSpawnOptions spawn = tags;
  spawn.base = placement.base;
  return spawn_robot(world, rig, shapes, robot_q, spawn, gains);
}

}  // namespace assistive_sim
