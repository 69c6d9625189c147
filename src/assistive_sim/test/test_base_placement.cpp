#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <jaco_model/forward_kinematics.hpp>
#include <jaco_model/inverse_kinematics.hpp>
#include <jaco_model/jaco.hpp>
#include <jaco_model/manipulability.hpp>
#include <stdexcept>

#include "assistive_sim/base_placement.hpp"

namespace assistive_sim {
namespace {

namespace jaco = jaco_model::jaco;

// The JLWKI of robot.py on a constructed Jacobian and limits, computed by hand.
TEST(Jlwki, MatchesAHandComputationOnAConstructedJacobianAndLimits) {
  // Limits [0, 2] (r = 1): mid-range q = 1 gives 1 - 0.5^21, a limit 0.5, q = 0.05 (margin
  // 0.05 = 0.05 r) 1 - 0.5^2 = 0.75, beyond the limit the 0.001 floor.
  EXPECT_DOUBLE_EQ(jaco_model::joint_limit_weight(1.0, 0.0, 2.0), 1.0 - std::pow(0.5, 21));
  EXPECT_DOUBLE_EQ(jaco_model::joint_limit_weight(0.0, 0.0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(jaco_model::joint_limit_weight(2.0, 0.0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(jaco_model::joint_limit_weight(0.05, 0.0, 2.0), 0.75);
  EXPECT_DOUBLE_EQ(jaco_model::joint_limit_weight(-3.0, 0.0, 2.0), 0.001);

  // J = [diag(2, 1, 1, 1, 1, 1) | e_1]: J W J^T = diag(4 w1 + w7, w2, ..., w6).
  jaco_model::Matrix6Xd jacobian = jaco_model::Matrix6Xd::Zero(6, 7);
  jacobian.leftCols<6>().diagonal() << 2, 1, 1, 1, 1, 1;
  jacobian(0, 6) = 1.0;
  const double q[7] = {1.0, 0.0, 0.05, 1.0, 2.0, 1.0, 0.05};
  Eigen::VectorXd w(7);
  for (int i = 0; i < 7; ++i) w[i] = jaco_model::joint_limit_weight(q[i], 0.0, 2.0);
  const double mid = 1.0 - std::pow(0.5, 21);
  const double d[6] = {4 * mid + 0.75, 0.5, 0.75, mid, 0.5, mid};
  double det = 1.0, trace = 0.0;
  for (double x : d) {
    det *= x;
    trace += x;
  }
  EXPECT_NEAR(jaco_model::weighted_isotropy(jacobian, w), std::pow(det, 1.0 / 6) / (trace / 6),
              1e-12);
  // Isotropic and far from the limits: 1; a rank-deficient Jacobian: 0.
  EXPECT_NEAR(jaco_model::weighted_isotropy(jaco_model::Matrix6Xd::Identity(6, 6),
                                            Eigen::VectorXd::Ones(6)),
              1.0, 1e-12);
  jacobian.row(5).setZero();
  EXPECT_EQ(jaco_model::weighted_isotropy(jacobian, w), 0.0);
  EXPECT_THROW(jaco_model::weighted_isotropy(jacobian, Eigen::VectorXd::Ones(6)),
               std::invalid_argument);
}

class BasePlacementTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new jaco_model::Model(jaco::load_jaco_model());
    const jaco::TaskPlacement& placement = jaco::task_placement(jaco::Task::kArmManipulation);
    frame_ = model_->frame_id(jaco::kEndEffectorLink);
    start_.linear() = jaco::rpy_matrix(placement.ee_rpy);
    start_.translation() = placement.ee_target;
    nominal_ = placement.base_pose();
    // The seed: IK of the start pose at the nominal base with many restarts.
    jaco_model::Data data(*model_);
    jaco_model::IkRequest ik;
    ik.frame = frame_;
    ik.target = nominal_.inverse() * start_;
    ik.q_seed = 0.5 * (model_->lower_limits + model_->upper_limits);
    ik.max_attempts = 200;
    jaco_model::IkResult solution;
    ASSERT_TRUE(jaco_model::solve_ik(*model_, data, ik, solution));
    seed_q_ = new Eigen::VectorXd(solution.q);
  }
  static void TearDownTestSuite() {
    delete model_;
    delete seed_q_;
  }

  // Arm Manipulation's search: nominal base (-1.1, 0.75, 0.6), start pose (-1, 0.4, 0.8) with
  // Euler (0, pi/2, 0), goals near a supine person's right wrist, waist, elbow and stomach.
  static BasePlacementRequest request() {
    BasePlacementRequest r;
    r.frame = frame_;
    r.q_seed = *seed_q_;
    r.nominal_position = nominal_.translation();
    r.start_pose = start_;
    r.goals = {{-0.55, -0.25, 0.75}, {-0.25, -0.1, 0.8}, {-0.55, 0.0, 0.75}, {-0.25, 0.05, 0.8}};
    return r;
  }

  static jaco_model::Model* model_;
  static Eigen::VectorXd* seed_q_;
  static int frame_;
  static Eigen::Isometry3d start_, nominal_;
};
jaco_model::Model* BasePlacementTest::model_ = nullptr;
Eigen::VectorXd* BasePlacementTest::seed_q_ = nullptr;
int BasePlacementTest::frame_ = -1;
Eigen::Isometry3d BasePlacementTest::start_ = Eigen::Isometry3d::Identity();
Eigen::Isometry3d BasePlacementTest::nominal_ = Eigen::Isometry3d::Identity();

TEST_F(BasePlacementTest, PicksABaseFromWhichTheStartPoseIsReachable) {
  jaco_model::Data data(*model_);
  const BasePlacementRequest r = request();
  BasePlacementResult result;
  const auto begin = std::chrono::steady_clock::now();
  ASSERT_TRUE(find_base_placement(*model_, data, r, result));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  std::printf("base placement: %d candidates, %d IK solves, %.2f ms\n", result.candidates_drawn,
              result.ik_solves, ms);
  EXPECT_EQ(result.candidates_drawn, 50);
  EXPECT_GE(result.candidate, 0);
  EXPECT_LT(result.candidate, 50);
  EXPECT_GE(result.goals_reached, 1);
  EXPECT_LE(result.goals_reached, 5);
  EXPECT_GT(result.manipulability, 0.0);
  EXPECT_LE(result.manipulability, result.goals_reached);  // each JLWKI is within [0, 1]

  // The base lies in the sampled box and yaw range, upright.
  EXPECT_GE(result.offset.x(), -0.5);
  EXPECT_LE(result.offset.x(), 0.0);
  EXPECT_GE(result.offset.y(), -0.5);
  EXPECT_LE(result.offset.y(), 0.5);
  EXPECT_EQ(result.offset.z(), 0.0);
  EXPECT_LE(std::abs(result.yaw), 30.0 * M_PI / 180.0);
  EXPECT_TRUE(result.base.translation().isApprox(r.nominal_position + result.offset));
  EXPECT_NEAR((result.base.linear() * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-12);

  // q_start puts the end effector at the start pose from that base, within the tolerances.
  jaco_model::forward_kinematics(*model_, data, result.q_start);
  const Eigen::Isometry3d ee = result.base * jaco_model::frame_pose(*model_, data, frame_);
  EXPECT_LT((ee.translation() - start_.translation()).norm(), r.ik_position_tolerance);
  EXPECT_LT(Eigen::AngleAxisd(ee.linear() * start_.linear().transpose()).angle(),
            r.ik_orientation_tolerance);
  for (int i = 0; i < model_->nq; ++i) {
    EXPECT_GE(result.q_start[i], model_->lower_limits[i]);
    EXPECT_LE(result.q_start[i], model_->upper_limits[i]);
  }
}

TEST_F(BasePlacementTest, MoreCandidatesNeverScoreWorse) {
  jaco_model::Data data(*model_);
  BasePlacementRequest r = request();
  BasePlacementResult previous;
  for (int candidates : {1, 5, 20, 50}) {
    r.candidates = candidates;
    BasePlacementResult result;
    // Candidate i is the same draw whatever the count, so the best of more can only be better.
    if (!find_base_placement(*model_, data, r, result)) continue;
    if (previous.found) {
      EXPECT_TRUE(result.goals_reached > previous.goals_reached ||
                  (result.goals_reached == previous.goals_reached &&
                   result.manipulability >= previous.manipulability))
          << candidates << " candidates";
    }
    previous = result;
  }
  EXPECT_TRUE(previous.found);
}

TEST_F(BasePlacementTest, SameSeedGivesTheSameBaseAndAnotherSeedAnother) {
  jaco_model::Data data(*model_);
  BasePlacementRequest r = request();
  BasePlacementResult a, b, c;
  r.seed = 7;
  find_base_placement(*model_, data, r, a);
  find_base_placement(*model_, data, r, b);
  EXPECT_TRUE(a.found);
  EXPECT_EQ(a.candidate, b.candidate);
  EXPECT_TRUE(a.base.matrix() == b.base.matrix());
  EXPECT_EQ(a.q_start, b.q_start);
  EXPECT_EQ(a.manipulability, b.manipulability);
  r.seed = 8;
  find_base_placement(*model_, data, r, c);
  EXPECT_FALSE(c.base.isApprox(a.base, 1e-9));
}

TEST_F(BasePlacementTest, AnUnreachableStartPoseIsReportedAfterTheCandidateLimit) {
  jaco_model::Data data(*model_);
  BasePlacementRequest r = request();
  r.start_pose.translation() = Eigen::Vector3d(5.0, 5.0, 5.0);
  r.candidate_limit = 60;
  BasePlacementResult result;
  EXPECT_FALSE(find_base_placement(*model_, data, r, result));
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.candidates_drawn, 60);
  EXPECT_EQ(result.ik_solves, 60);  // goals are not tried without the start pose
  EXPECT_EQ(result.q_start, r.q_seed);
}

TEST_F(BasePlacementTest, RejectsBadRequests) {
  jaco_model::Data data(*model_);
  BasePlacementResult result;
  BasePlacementRequest r = request();
  r.frame = 1000;
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
  r = request();
  r.q_seed = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
  r = request();
  r.candidates = 0;
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
  r = request();
  r.offset_low.x() = 1.0;
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
  r = request();
  r.goals[1].x() = std::nan("");
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
  r = request();
  r.ik_position_tolerance = 0.0;
  EXPECT_THROW(find_base_placement(*model_, data, r, result), std::invalid_argument);
}

}  // namespace
}  // namespace assistive_sim
