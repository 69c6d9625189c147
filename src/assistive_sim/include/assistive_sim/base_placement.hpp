#pragma once
// Assistive Gym's robot base-pose search for the bed tasks (robot.py position_robot_toc,
// shared/reference/assistive_gym.md §2.3): draw seeded candidate bases around a nominal pose,
// score each by IK reachability of a start pose and of position goals, keep the best by goals
// reached, then by the summed joint-limit-weighted kinematic isotropy (JLWKI). Pure kinematics on
// jaco_model: no Bullet, no collision checks (the reference runs it with check_env_collisions
// off).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <jaco_model/data.hpp>
#include <jaco_model/model.hpp>
#include <vector>

namespace assistive_sim {

struct BasePlacementRequest {
  int frame = -1;          // the frame placed at the goals (end effector), jaco_model frame id
  Eigen::VectorXd q_seed;  // (nq) IK seed of the start pose at every candidate (e.g. the
                           // solution at the nominal base); goals start from the start solution
  // Candidate base (world): nominal_position + (U(offset_low.x, offset_high.x), U(.y, .y),
  // U(.z, .z)), yaw nominal_yaw + U(-yaw_range, yaw_range); the robot stands upright.
  Eigen::Vector3d nominal_position = Eigen::Vector3d::Zero();
  double nominal_yaw = 0.0;                                       // rad
  Eigen::Vector3d offset_low = Eigen::Vector3d(-0.5, -0.5, 0.0);  // robot.py right_side,
  Eigen::Vector3d offset_high = Eigen::Vector3d(0.0, 0.5, 0.0);   // random_position 0.5
  double yaw_range = 30.0 * M_PI / 180.0;                         // robot.py random_rotation 30 deg
  int candidates = 50;        // attempts=50 (bed_bathing.py, arm_manipulation.py)
  int candidate_limit = 500;  // robot.py keeps drawing until one reaches the start pose; stop here
  // Goal 0: the pose that must be reached (position and orientation), world.
  Eigen::Isometry3d start_pose = Eigen::Isometry3d::Identity();
  // Goals 1..n: positions (world), orientation free.
  std::vector<Eigen::Vector3d> goals;
  // robot.py ik_random_restarts as the search calls it: max_iterations 100, 1 restart,
  // success_threshold 0.03 on the position (m) and on the quaternion difference norm, which is
  // 2 sin(angle / 4), i.e. about angle / 2: 0.06 rad.
  int ik_iterations = 100;
  int ik_attempts = 1;
  double ik_position_tolerance = 0.03;
  double ik_orientation_tolerance = 0.06;
  std::uint64_t seed = 1001;  // candidate generator; Assistive Gym's default seed
};

struct BasePlacementResult {
  bool found = false;                                      // some candidate reached the start pose
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // chosen base pose, world
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // its random offset (the nightstand shares it)
  double yaw = 0.0;                                  // its yaw, rad
  Eigen::VectorXd q_start;      // (nq) IK solution of the start pose at `base` (q_seed if !found)
  int goals_reached = 0;        // of 1 + goals.size(), the start pose included (robot.py counts it)
  double manipulability = 0.0;  // sum of JLWKI over the goals reached
  int candidate = -1;           // index of the chosen candidate
  int candidates_drawn = 0;     // candidates drawn (> request.candidates only if none reached)
  int ik_solves = 0;            // IK problems solved (the cost of the search)

  void clear() { *this = BasePlacementResult(); }
};

/// The candidate base of index `i` is drawn from one generator seeded by request.seed (three
/// uniforms per candidate: x, y, yaw; z only if its range is non-empty). A candidate scores if
/// its start pose IK succeeds; the best has the most goals reached, then the larger JLWKI sum,
/// the earlier index on ties. Goals that cannot change the ranking are not solved, so the result
/// equals an exhaustive evaluation. Deterministic for a given request. Uses `data` as scratch.
/// Returns result.found. Throws std::invalid_argument on a bad frame, q_seed, count, range or
/// non-finite pose.
bool find_base_placement(const jaco_model::Model& model, jaco_model::Data& data,
                         const BasePlacementRequest& request, BasePlacementResult& result);

}  // namespace assistive_sim
