#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "jaco_model/inverse_kinematics.hpp"
#include "test_support.hpp"

namespace {

using jaco_model::Data;
using jaco_model::IkRequest;
using jaco_model::IkResult;
using jaco_model::Model;
using jaco_model::random_configuration;
using jaco_model::test_support::jaco;
using testing::HasSubstr;
using testing::ThrowsMessage;

bool within_limits(const Model& model, const Eigen::VectorXd& q) {
  return (q.array() >= model.lower_limits.array()).all() &&
         (q.array() <= model.upper_limits.array()).all();
}

IkRequest end_effector_request(const Model& model) {
  IkRequest request;
  request.frame = model.frame_id("j2s7s300_end_effector");
  request.q_seed = Eigen::VectorXd::Zero(model.nq);
  return request;
}

// A configuration away from the zero pose.
Eigen::VectorXd goal_configuration(const Model& model) {
  Eigen::VectorXd goal = Eigen::VectorXd::Zero(model.nq);
  goal.head<7>() << 1.0, 2.5, 0.5, 2.0, 0.3, 3.5, 0.2;
  return goal;
}

// An end-effector request whose target is the pose the end effector has at `q`.
IkRequest request_to_reach(const Model& model, Data& data, const Eigen::VectorXd& q) {
  IkRequest request = end_effector_request(model);
  jaco_model::forward_kinematics(model, data, q);
  request.target = jaco_model::frame_pose(model, data, request.frame);
  return request;
}

TEST(SolveIk, RoundTripsAThousandRandomReachablePoses) {
  const Model& model = jaco();
  Data data(model);
  std::mt19937_64 rng(2024);
  IkRequest request = end_effector_request(model);
  IkResult result;
  int good = 0;
  const int trials = 1000;
  for (int trial = 0; trial < trials; ++trial) {
    jaco_model::forward_kinematics(model, data, random_configuration(model, rng));
    request.target = jaco_model::frame_pose(model, data, request.frame);
    request.seed = trial;
    jaco_model::solve_ik(model, data, request, result);
    // Check the answer with an independent FK rather than trusting the reported errors.
    jaco_model::forward_kinematics(model, data, result.q);
    const Eigen::Isometry3d& reached = jaco_model::frame_pose(model, data, request.frame);
    const double position_error = (reached.translation() - request.target.translation()).norm();
    const double orientation_error =
        jaco_model::test_support::rotation_angle(reached.linear(), request.target.linear());
    good += result.success && position_error < 1e-3 && orientation_error < 0.01 &&
            within_limits(model, result.q);
  }
  EXPECT_GE(good, 0.99 * trials);
}

TEST(SolveIk, PositionOnlyRequestReachesThePointWithAnyOrientation) {
  const Model& model = jaco();
  Data data(model);
  IkRequest request = end_effector_request(model);
  request.match_orientation = false;
  request.target.translation() << 0.3, -0.4, 0.5;
  request.target.linear() = Eigen::Matrix3d::Zero();  // ignored
  request.target.linear()(0, 0) = 1.0;
  IkResult result;
  ASSERT_TRUE(jaco_model::solve_ik(model, data, request, result));
  jaco_model::forward_kinematics(model, data, result.q);
  EXPECT_LT((jaco_model::frame_pose(model, data, request.frame).translation() -
             request.target.translation())
                .norm(),
            1e-4);
  EXPECT_EQ(result.orientation_error, 0.0);
}

TEST(SolveIk, SameRequestGivesTheSameSolution) {
  const Model& model = jaco();
  Data data(model);
  const Eigen::VectorXd goal = goal_configuration(model);
  IkRequest request = request_to_reach(model, data, goal);
  request.q_seed[1] = M_PI;  // a stretched-out seed, far from the goal
  request.q_seed[3] = M_PI;
  request.seed = 99;
  IkResult first, second;
  jaco_model::solve_ik(model, data, request, first);
  jaco_model::solve_ik(model, data, request, second);
  EXPECT_TRUE(first.success);
  EXPECT_EQ(first.q, second.q);
  EXPECT_EQ(first.attempts, second.attempts);
}

TEST(SolveIk, RandomFirstAttemptsReachTheTargetWithArmConfigurationsThatDifferPerSeed) {
  const Model& model = jaco();
  Data data(model);
  const Eigen::VectorXd goal = goal_configuration(model);
  IkRequest request = request_to_reach(model, data, goal);
  request.q_seed = goal;  // from the seed, the first attempt would return the goal itself
  request.first_attempt_from_seed = false;
  std::vector<Eigen::VectorXd> solutions;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    request.seed = seed;
    IkResult result;
    ASSERT_TRUE(jaco_model::solve_ik(model, data, request, result)) << "seed " << seed;
    jaco_model::forward_kinematics(model, data, result.q);
    EXPECT_LT((jaco_model::frame_pose(model, data, request.frame).translation() -
               request.target.translation())
                  .norm(),
              1e-3);
    EXPECT_TRUE(within_limits(model, result.q));
    solutions.push_back(result.q);
  }
  // The 7-DoF arm's redundancy: distinct seeds land on distinct configurations.
  int distinct_pairs = 0;
  for (std::size_t a = 0; a < solutions.size(); ++a) {
    for (std::size_t b = a + 1; b < solutions.size(); ++b) {
      distinct_pairs += (solutions[a] - solutions[b]).head<7>().norm() > 0.1;
    }
  }
  EXPECT_GE(distinct_pairs, 20);  // of 28
  EXPECT_GT((solutions[0] - goal).head<7>().norm(), 1e-3);
}

TEST(SolveIk, RejectedSolutionsTriggerRestarts) {
  const Model& model = jaco();
  Data data(model);
  IkRequest request = end_effector_request(model);
  request.target.translation() << 0.2, 0.3, 0.6;
  int calls = 0;
  request.accept = [&calls](const Eigen::VectorXd&) { return ++calls > 3; };
  IkResult result;
  ASSERT_TRUE(jaco_model::solve_ik(model, data, request, result));
  EXPECT_EQ(calls, 4);
  EXPECT_GE(result.attempts, 4);
}

TEST(SolveIk, UnreachableTargetFailsWithTheClosestAttemptWithinLimits) {
  const Model& model = jaco();
  Data data(model);
  IkRequest request = end_effector_request(model);
  request.match_orientation = false;
  request.target.translation() << 3.0, 0.0, 0.3;
  request.max_attempts = 5;
  IkResult result;
  EXPECT_FALSE(jaco_model::solve_ik(model, data, request, result));
  EXPECT_EQ(result.attempts, 5);
  EXPECT_TRUE(within_limits(model, result.q));
  // The arm reaches about 1 m from its shoulder (0.2755 m up the base).
  EXPECT_GT(result.position_error, 1.5);
  EXPECT_LT(result.position_error, 2.3);
}

TEST(SolveIk, JointsThatDoNotMoveTheFrameKeepTheirSeedValues) {
  const Model& model = jaco();
  Data data(model);
  IkRequest request = end_effector_request(model);
  request.q_seed.tail<3>() << 0.2, 0.7, 1.33;
  request.target.translation() << 0.2, 0.3, 0.6;
  IkResult result;
  ASSERT_TRUE(jaco_model::solve_ik(model, data, request, result));
  EXPECT_EQ(result.q.tail<3>(), request.q_seed.tail<3>());
}

TEST(SolveIk, SolvesThePlanarSample) {
  const Model model = jaco_model::sample::planar_3dof();
  Data data(model);
  IkRequest request;
  request.frame = model.frame_id("tip");
  request.q_seed = Eigen::Vector3d::Zero();
  request.target = Eigen::Isometry3d(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  request.target.translation() << 0.6, 0.9, 0.0;
  IkResult result;
  ASSERT_TRUE(jaco_model::solve_ik(model, data, request, result));
  EXPECT_NEAR(result.q.sum(), 1.0, 1e-3);
  // The solver leaves the solution's kinematics in data.
  EXPECT_EQ(data.q, result.q);
  EXPECT_LT((jaco_model::frame_pose(model, data, request.frame).translation() -
             request.target.translation())
                .norm(),
            request.position_tolerance);
}

TEST(SolveIk, BadRequestsNameTheField) {
  const Model& model = jaco();
  Data data(model);
  IkResult result;
  IkRequest request = end_effector_request(model);
  request.frame = -1;
  EXPECT_THAT([&] { jaco_model::solve_ik(model, data, request, result); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("request.frame")));
  request = end_effector_request(model);
  request.q_seed = Eigen::VectorXd::Zero(7);
  EXPECT_THAT([&] { jaco_model::solve_ik(model, data, request, result); },
              ThrowsMessage<std::invalid_argument>(
                  testing::AllOf(HasSubstr("request.q_seed"), HasSubstr("expected 10"))));
  request = end_effector_request(model);
  request.position_tolerance = 0.0;
  EXPECT_THAT([&] { jaco_model::solve_ik(model, data, request, result); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("position_tolerance")));
  request = end_effector_request(model);
  request.max_attempts = 0;
  EXPECT_THAT([&] { jaco_model::solve_ik(model, data, request, result); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("max_attempts")));
}

}  // namespace
