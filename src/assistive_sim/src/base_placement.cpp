#include "assistive_sim/base_placement.hpp"

#include <jaco_model/inverse_kinematics.hpp>
#include <jaco_model/manipulability.hpp>
#include <random>
#include <stdexcept>
#include <string>

namespace assistive_sim {
namespace {

void check_request(const jaco_model::Model& model, const BasePlacementRequest& request) {
  model.check_frame(request.frame, "find_base_placement: request.frame");
  model.check_configuration(request.q_seed, "find_base_placement: request.q_seed");
  if (request.candidates < 1 || request.candidate_limit < request.candidates)
    throw std::invalid_argument(
        "find_base_placement: expected 1 <= request.candidates <= request.candidate_limit (got " +
        std::to_string(request.candidates) + ", " + std::to_string(request.candidate_limit) + ")");
  if (!(request.offset_low.array() <= request.offset_high.array()).all() ||
      !request.offset_low.allFinite() || !request.offset_high.allFinite())
    throw std::invalid_argument(
        "find_base_placement: request.offset_low must be finite and <= offset_high per axis");
  if (!(request.yaw_range >= 0.0) || !std::isfinite(request.yaw_range) ||
      !std::isfinite(request.nominal_yaw) || !request.nominal_position.allFinite())
    throw std::invalid_argument(
        "find_base_placement: request.nominal_position, nominal_yaw must be finite and "
        "yaw_range >= 0 (got " +
        std::to_string(request.yaw_range) + ")");
  if (!request.start_pose.matrix().allFinite())
    throw std::invalid_argument("find_base_placement: request.start_pose is not finite");
  for (std::size_t g = 0; g < request.goals.size(); ++g) {
    if (!request.goals[g].allFinite())
      throw std::invalid_argument("find_base_placement: request.goals[" + std::to_string(g) +
                                  "] is not finite");
  }
  if (request.ik_iterations < 1 || request.ik_attempts < 1 ||
      !(request.ik_position_tolerance > 0.0) || !(request.ik_orientation_tolerance > 0.0))
    throw std::invalid_argument(
        "find_base_placement: IK iterations and attempts must be >= 1 and tolerances > 0");
}

// U(low, high) from the top 53 bits of a std::mt19937_64 draw: the same on every standard
// library (std::uniform_real_distribution is not).
double uniform(std::mt19937_64& rng, double low, double high) {
  return low + (high - low) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Candidate {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

Candidate draw_candidate(const BasePlacementRequest& request, std::mt19937_64& rng) {
  Candidate c;
  for (int a = 0; a < 3; ++a) {
    c.offset[a] = request.offset_low[a] < request.offset_high[a]
                      ? uniform(rng, request.offset_low[a], request.offset_high[a])
                      : request.offset_low[a];
  }
  c.yaw = request.nominal_yaw + uniform(rng, -request.yaw_range, request.yaw_range);
  c.base.translation() = request.nominal_position + c.offset;
  c.base.linear() = Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return c;
}

}  // namespace

bool find_base_placement(const jaco_model::Model& model, jaco_model::Data& data,
                         const BasePlacementRequest& request, BasePlacementResult& result) {
  check_request(model, request);
  result.clear();
  result.q_start = request.q_seed;
  std::mt19937_64 rng(request.seed);
  const int goal_count = 1 + static_cast<int>(request.goals.size());

  jaco_model::IkRequest ik;
  ik.frame = request.frame;
  ik.max_iterations = request.ik_iterations;
  ik.max_attempts = request.ik_attempts;
  ik.position_tolerance = request.ik_position_tolerance;
  ik.orientation_tolerance = request.ik_orientation_tolerance;
  jaco_model::IkResult solution;
  Eigen::VectorXd q_start;

  for (int index = 0; index < request.candidate_limit; ++index) {
    if (index >= request.candidates && result.found) break;
    const Candidate candidate = draw_candidate(request, rng);
    ++result.candidates_drawn;
    const Eigen::Isometry3d to_base = candidate.base.inverse();

    // Goal 0, the start pose, must be reached with its orientation.
    ik.target = to_base * request.start_pose;
    ik.match_orientation = true;
    ik.q_seed = request.q_seed;
    ik.seed = rng();  // restarts (only used with ik_attempts > 1)
    ++result.ik_solves;
    if (!jaco_model::solve_ik(model, data, ik, solution)) continue;
    q_start = solution.q;
    int reached = 1;
    double manipulability = jaco_model::manipulability(model, data, solution.q, request.frame);

    // Position goals, each solved from the start solution.
    ik.match_orientation = false;
    ik.q_seed = q_start;
    for (int g = 1; g < goal_count; ++g) {
      if (result.found && reached + (goal_count - g) < result.goals_reached) break;  // cannot win
      ik.target = Eigen::Isometry3d::Identity();
      ik.target.translation() = to_base * request.goals[static_cast<std::size_t>(g - 1)];
      ++result.ik_solves;
      if (!jaco_model::solve_ik(model, data, ik, solution)) continue;
      ++reached;
      manipulability += jaco_model::manipulability(model, data, solution.q, request.frame);
    }

    if (!result.found || reached > result.goals_reached ||
        (reached == result.goals_reached && manipulability > result.manipulability)) {
      result.found = true;
      result.base = candidate.base;
      result.offset = candidate.offset;
      result.yaw = candidate.yaw;
      result.q_start = q_start;
      result.goals_reached = reached;
      result.manipulability = manipulability;
      result.candidate = index;
    }
  }
  return result.found;
}

}  // namespace assistive_sim
