#pragma once
// What both bed tasks (Bed Bathing, Arm Manipulation; assistive_gym.md §2.3-2.4) draw and place
// at reset, in the reference's order: the supine person, then the robot's base by the base-pose
// search (robot.py position_robot_toc), then the robot at that base in its start pose.
#include <human_model/impairment.hpp>
#include <human_model/joint_limits.hpp>
#include <human_model/kinematics.hpp>
#include <memory>
#include <random>
#include <vector>

#include "assistive_sim/base_placement.hpp"
#include "assistive_sim/human_rig.hpp"
#include "assistive_sim/robot_rig.hpp"

namespace assistive_sim {

/// The person of a bed task before it settles.
struct SupinePersonDraw {
  int sex = 0;  // index into HumanRigs::rigs
  human_model::Impairment impairment;
  human_model::JointLimits limits;  // the rig's limits scaled by the impairment
  human_model::Configuration pose;  // supine at the base position, with its joint noise
};

/// Draws the sex (50/50), the impairment from `impairments` with the right-arm joints
/// controllable, and the supine pose at `base_position` within the limits the impairment scales.
SupinePersonDraw draw_supine_person(const HumanRigs& humans,
                                    const std::vector<human_model::ImpairmentKind>& impairments,
                                    const Eigen::Vector3d& base_position, std::mt19937_64& rng);

/// The base-pose search of a bed task: `candidates` bases around the rig's placement, the start
/// pose at `start_position` + U(+-start_jitter) per axis with the placement's end-effector
/// orientation, then the position `goals` (world). Writes the chosen base into `result`.
void place_robot_by_the_bed(const RobotRig& rig, jaco_model::Data& data, int candidates,
                            const Eigen::Vector3d& start_position, double start_jitter,
                            std::vector<Eigen::Vector3d> goals, std::mt19937_64& rng,
                            BasePlacementResult& result);

/// The robot at `placement`'s base in its start pose, the fingers open on the tool, tagged and
/// filtered as `tags` says (its base is the placement's).
std::unique_ptr<MultiBodyInstance> spawn_placed_robot(World& world, const RobotRig& rig,
                                                      const BulletShapes& shapes,
                                                      const BasePlacementResult& placement,
                                                      const RobotSpawnOptions& tags,
                                                      const RobotGains& gains);

}  // namespace assistive_sim
