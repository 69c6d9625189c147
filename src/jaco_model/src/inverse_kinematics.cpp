#include "jaco_model/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "jaco_model/forward_kinematics.hpp"
#include "kinematic_chain.hpp"

namespace jaco_model {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Levenberg-Marquardt damping: start, bounds and the factors applied after a good or bad step.
constexpr double kInitialDamping = 1e-3;
constexpr double kMinDamping = 1e-9;
constexpr double kMaxDamping = 1e6;  // beyond it the attempt is stuck at a limit or singularity
constexpr double kDampingDecrease = 0.3;
constexpr double kDampingIncrease = 10.0;

void check_request(const Model& model, const IkRequest& request) {
  model.check_frame(request.frame, "solve_ik: request.frame");
  model.check_configuration(request.q_seed, "solve_ik: request.q_seed");
  if (!(request.position_tolerance > 0.0))
    throw std::invalid_argument("solve_ik: request.position_tolerance must be > 0 (got " +
                                std::to_string(request.position_tolerance) + ")");
  if (request.match_orientation && !(request.orientation_tolerance > 0.0))
    throw std::invalid_argument("solve_ik: request.orientation_tolerance must be > 0 (got " +
                                std::to_string(request.orientation_tolerance) + ")");
  if (request.max_iterations < 1 || request.max_attempts < 1)
    throw std::invalid_argument(
        "solve_ik: request.max_iterations and max_attempts must be >= 1 (got " +
        std::to_string(request.max_iterations) + ", " + std::to_string(request.max_attempts) + ")");
  if (!request.target.matrix().allFinite())
    throw std::invalid_argument("solve_ik: request.target contains a NaN or infinite entry");
}

// splitmix64: a small, portable generator so restarts are the same on every standard library.
class RestartGenerator {
 public:
  explicit RestartGenerator(std::uint64_t seed) : state_(seed) {}
  double uniform(double low, double high) {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return low + (high - low) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

struct Attempt {
  Vector6d error;  // position error (m), then rotation error (rad) or zeros
  double position_error = 0.0;
  double orientation_error = 0.0;
  double cost = 0.0;  // squared norm of `error`
};

class Solver {
 public:
  Solver(const Model& model, const IkRequest& request)
      : request_(request), chain_(model, request.frame) {
    lower_.resize(chain_.dof());
    upper_.resize(chain_.dof());
    sample_lower_.resize(chain_.dof());
    sample_upper_.resize(chain_.dof());
    for (int i = 0; i < chain_.dof(); ++i) {
      const Joint& joint = model.joints[model.q_joints[chain_.q_index(i)]];
      lower_[i] = joint.lower;
      upper_[i] = joint.upper;
      // One turn covers every orientation of a continuous joint.
      const bool continuous = joint.type == JointType::kContinuous;
      sample_lower_[i] = continuous ? std::max(joint.lower, -M_PI) : joint.lower;
      sample_upper_[i] = continuous ? std::min(joint.upper, M_PI) : joint.upper;
    }
  }

  const KinematicChain& chain() const { return chain_; }

  ChainVector random_angles(RestartGenerator& generator) const {
    ChainVector angles(chain_.dof());
    for (int i = 0; i < chain_.dof(); ++i)
      angles[i] = generator.uniform(sample_lower_[i], sample_upper_[i]);
    return angles;
  }

  ChainVector clamp(const ChainVector& angles) const {
    return angles.cwiseMax(lower_).cwiseMin(upper_);
  }

  bool converged(const Attempt& attempt) const {
    return attempt.position_error < request_.position_tolerance &&
           (!request_.match_orientation ||
            attempt.orientation_error < request_.orientation_tolerance);
  }

  Attempt measure(const Eigen::Isometry3d& pose) const {
    Attempt attempt;
    attempt.error.head<3>() = request_.target.translation() - pose.translation();
    attempt.position_error = attempt.error.head<3>().norm();
    if (request_.match_orientation) {
      const Eigen::AngleAxisd rotation(request_.target.linear() * pose.linear().transpose());
      attempt.error.tail<3>() = rotation.angle() * rotation.axis();
      attempt.orientation_error = std::abs(rotation.angle());
    } else {
      attempt.error.tail<3>().setZero();
    }
    attempt.cost = attempt.error.squaredNorm();
    return attempt;
  }

  // Damped least squares with Levenberg-Marquardt damping, projected onto the joint limits.
  // Updates `angles` in place and returns its error; adds the steps taken to `iterations`.
  Attempt descend(ChainVector& angles, int& iterations) const {
    Eigen::Isometry3d pose;
    ChainJacobian jacobian;
    chain_.evaluate(angles, pose, jacobian);
    Attempt current = measure(pose);
    double damping = kInitialDamping;
    for (int step = 0; step < request_.max_iterations && !converged(current); ++step) {
      ++iterations;
      if (!request_.match_orientation) jacobian.bottomRows<3>().setZero();
      // Coefficient-wise product: the matrices are tiny, and it avoids Eigen's GEMM kernel.
      Eigen::Matrix<double, 6, 6> normal = jacobian.lazyProduct(jacobian.transpose());
      normal.diagonal().array() += damping;
      const ChainVector candidate =
          clamp(angles + jacobian.transpose() * normal.ldlt().solve(current.error));
      Eigen::Isometry3d candidate_pose;
      ChainJacobian candidate_jacobian;
      chain_.evaluate(candidate, candidate_pose, candidate_jacobian);
      const Attempt next = measure(candidate_pose);
      if (next.cost < current.cost) {
        angles = candidate;
        current = next;
        jacobian = candidate_jacobian;
        damping = std::max(kMinDamping, damping * kDampingDecrease);
      } else {
        damping *= kDampingIncrease;
        if (damping > kMaxDamping) break;
      }
    }
    return current;
  }

 private:
  const IkRequest& request_;
  KinematicChain chain_;
  ChainVector lower_, upper_, sample_lower_, sample_upper_;
};

}  // namespace

bool solve_ik(const Model& model, Data& data, const IkRequest& request, IkResult& result) {
  if (!data.fits(model))
    throw std::logic_error("solve_ik: data was made for another model than '" + model.name + "'");
  check_request(model, request);
  result.clear();
  const Solver solver(model, request);
  RestartGenerator generator(request.seed);
  Eigen::VectorXd q = request.q_seed;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt_index = 0; attempt_index < request.max_attempts; ++attempt_index) {
    ChainVector angles = attempt_index == 0 && request.first_attempt_from_seed
                             ? solver.clamp(solver.chain().gather(request.q_seed))
                             : solver.random_angles(generator);
    ++result.attempts;
    const Attempt attempt = solver.descend(angles, result.iterations);
    for (int i = 0; i < solver.chain().dof(); ++i) q[solver.chain().q_index(i)] = angles[i];
    const bool solved = solver.converged(attempt) && (!request.accept || request.accept(q));
    if (solved || attempt.cost < best_cost) {
      best_cost = attempt.cost;
      result.q = q;
      result.position_error = attempt.position_error;
      result.orientation_error = attempt.orientation_error;
    }
    if (solved) {
      result.success = true;
      break;
    }
  }
  forward_kinematics(model, data, result.q);
  return result.success;
}

}  // namespace jaco_model
