#pragma once
// Damped least-squares inverse kinematics with joint limits and seeded random restarts.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>

#include "jaco_model/data.hpp"
#include "jaco_model/model.hpp"

namespace jaco_model {

struct IkRequest {
  int frame = -1;                                            // frame to place (Model::frame_id)
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // its desired pose, root frame
  Eigen::VectorXd q_seed;            // (nq) start of the first attempt; joints that do not move the
                                     // frame keep these values in the result
  bool match_orientation = true;     // false: position only (e.g. scoring base poses)
  double position_tolerance = 1e-4;  // m
  double orientation_tolerance = 1e-3;  // rad, angle of the rotation error
  int max_iterations = 100;             // Levenberg-Marquardt steps per attempt
  int max_attempts = 100;               // the seed, then uniform random restarts within limits
  bool first_attempt_from_seed = true;  // false: every attempt starts at random angles (q_seed
                                        // still fills the joints that do not move the frame)
  std::uint64_t seed = 1001;            // restart generator seed; Assistive Gym's default seed
  // Optional extra acceptance test of a converged q (e.g. collision-free in the simulator); a
  // rejected solution counts as a failed attempt.
  std::function<bool(const Eigen::VectorXd&)> accept;
};

struct IkResult {
  Eigen::VectorXd q;               // (nq) the solution, or else the least-error attempt (which
                                   // `accept` may have rejected)
  bool success = false;            // within both tolerances, limits respected and accepted
  double position_error = 0.0;     // m, of q
  double orientation_error = 0.0;  // rad, of q (0 when orientation is not matched)
  int attempts = 0;                // attempts started
  int iterations = 0;              // steps over all attempts

  void clear() { *this = IkResult(); }
};

/// Solves for q with the frame at request.target, every movable joint within its limits, and
/// leaves forward_kinematics(result.q) in `data`. Deterministic for a given request. Returns
/// result.success.
/// Throws std::invalid_argument on a bad frame id, q_seed, tolerance or count.
bool solve_ik(const Model& model, Data& data, const IkRequest& request, IkResult& result);

}  // namespace jaco_model
