#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <jaco_model/jacobian.hpp>
#include <stdexcept>

#include "assistive_sim/env.hpp"
#include "assistive_sim/feeding_task.hpp"
#include "assistive_sim/scripted_controller.hpp"
#include "assistive_sim/task_registry.hpp"
#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {
namespace {

TEST(ScriptedTaskTest, EveryScriptedTaskIsRegisteredAndItsControllerFitsItsTask) {
  for (const std::string& name : scripted_tasks()) {
    SCOPED_TRACE(name);
    EXPECT_THAT(registered_tasks(), testing::Contains(name));
    ScriptedTask scripted = make_scripted_task(name);
    ASSERT_NE(scripted.task, nullptr);
    ASSERT_NE(scripted.controller, nullptr);
    EXPECT_EQ(scripted.task->name(), name);
    Eigen::VectorXd observation;
    scripted.task->reset(1001, observation);
    scripted.controller->reset();
    const Eigen::VectorXd action = scripted.controller->act(observation);
    EXPECT_EQ(action.size(), scripted.task->action_size());
    EXPECT_LE(action.cwiseAbs().maxCoeff(), 1.0);
    EXPECT_THROW(scripted.controller->act(Eigen::VectorXd::Zero(observation.size() + 1)),
                 std::invalid_argument);
  }
}

TEST(ScriptedTaskTest, AnUnknownTaskIsAClearError) {
  try {
    make_scripted_task("cooking");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), testing::HasSubstr("'cooking'"));
    EXPECT_THAT(error.what(),
                testing::HasSubstr("feeding, drinking, bed_bathing, arm_manipulation"));
  }
}

// Successes, and the mean share of the targets success needs (Bed Bathing), over seeds 1001-1020.
struct ScriptedRecord {
  int successes = 0;
  double mean_share_of_needed = 0.0;
};

ScriptedRecord run_twenty_seeds(const std::string& task) {
  ScriptedTask scripted = make_scripted_task(task);
  Env env(std::move(scripted.task), EnvConfig{});
  ScriptedRecord record;
  for (std::uint64_t seed = 1001; seed < 1021; ++seed) {
    Eigen::VectorXd observation = env.reset(seed);
    scripted.controller->reset();
    StepResult result;
    do {
      env.step(scripted.controller->act(observation), result);
      observation = result.observation;
    } while (!result.terminated && !result.truncated);
    if (result.info.success) ++record.successes;
    if (task == "bed_bathing") {
      const double needed = std::ceil(0.3 * result.info.counter("targets"));
      record.mean_share_of_needed +=
          std::min(1.0, result.info.counter("targets_cleaned") / needed) / 20.0;
    }
  }
  return record;
}

class ScriptedControllerTest : public testing::TestWithParam<std::string> {};

TEST_P(ScriptedControllerTest, SucceedsOnAtLeastEightyPercentOfTwentySeeds) {
  EXPECT_GE(run_twenty_seeds(GetParam()).successes, 16);
}

// Bed Bathing's controller is not there yet (README, Scripted controllers): 9 of 20 here.
INSTANTIATE_TEST_SUITE_P(EveryTaskButBedBathing, ScriptedControllerTest,
                         testing::Values("feeding", "drinking", "arm_manipulation"));

TEST(ScriptedBedBathingTest, CleansMostOfWhatSuccessNeedsAndSucceedsOnSomeSeeds) {
  const ScriptedRecord record = run_twenty_seeds("bed_bathing");
  EXPECT_GE(record.mean_share_of_needed, 0.8);  // 0.87 measured
  EXPECT_GE(record.successes, 5);               // 9 measured; PPO at 2 M steps: 8.5 %
}

class ToolIkStepTest : public testing::Test {
 protected:
  void SetUp() override {
    assets_ = FeedingAssets::load();
    const RobotRig& rig = assets_->robot;
    data_ = std::make_unique<jaco_model::Data>(rig.kinematics);
    jacobian_ = jaco_model::frame_jacobian(rig.kinematics, *data_, rig.nominal_kinematics_q(),
                                           rig.tool_frame);
  }
  // The rotation (axis * angle) that the action's joint deltas give the tool, to first order.
  Eigen::Vector3d rotation_of(const Eigen::VectorXd& action) const {
    const RobotRig& rig = assets_->robot;
    const RobotGains& gains = assets_->config.gains;
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
    for (int a = 0; a < 7; ++a) {
      rotation += jacobian_.col(rig.arm_kinematics_index[a]).tail<3>() * action[a] *
                  gains.action_multiplier * gains.frame_skip;
    }
    return rotation;
  }
  std::shared_ptr<const FeedingAssets> assets_;
  std::unique_ptr<jaco_model::Data> data_;
  jaco_model::Matrix6Xd jacobian_;
};

TEST_F(ToolIkStepTest, ARotationAboutTheFreeAxisAsksForNothing) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  ToolIkStep step;
  step.rotation_error = 0.02 * axis;
  step.free_axis = axis;
  const Eigen::VectorXd action =
      tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains);
  EXPECT_LT(action.norm(), 1e-12);

  step.free_axis.setZero();  // the whole orientation controlled: the tool turns about the axis
  const Eigen::Vector3d turned =
      rotation_of(tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains));
  EXPECT_GT(turned.dot(axis), 0.9 * 0.02);
}

TEST_F(ToolIkStepTest, WithAFreeAxisTheOtherRotationsAreStillFollowed) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  ToolIkStep step;
  step.rotation_error = Eigen::Vector3d(0.02, 0.0, 0.01);
  step.free_axis = axis;
  const Eigen::Vector3d turned =
      rotation_of(tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains));
  EXPECT_NEAR(turned.x(), 0.02, 0.002);  // the error off the free axis, damped a little
  EXPECT_NEAR(turned.y(), 0.0, 0.002);
}

TEST_F(ToolIkStepTest, JointWeightsSlowTheirJointsAndOnesChangeNothing) {
  ToolIkStep step;
  step.position_error = Eigen::Vector3d(0.01, -0.02, 0.015);
  step.rotation_error = Eigen::Vector3d(0.0, 0.01, 0.0);
  const Eigen::VectorXd plain =
      tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains);
  step.joint_weights = Eigen::VectorXd::Ones(7);
  EXPECT_TRUE(tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains)
                  .isApprox(plain, 1e-12));
  step.joint_weights[3] = 0.0;
  const Eigen::VectorXd held =
      tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains);
  EXPECT_EQ(held[3], 0.0);
  EXPECT_GT(plain.cwiseAbs()[3], 1e-3);
  step.joint_weights = Eigen::VectorXd::Ones(6);
  EXPECT_THAT([&] { tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("joint_weights")));
}

TEST_F(ToolIkStepTest, AZeroRotationWeightLeavesOnlyThePosition) {
  ToolIkStep step;
  step.position_error = Eigen::Vector3d(0.01, -0.02, 0.015);
  step.rotation_weight = 0.0;
  const Eigen::VectorXd position_only =
      tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains);
  step.rotation_error = Eigen::Vector3d(0.05, -0.03, 0.02);
  EXPECT_TRUE(tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains)
                  .isApprox(position_only, 1e-12));
  step.rotation_weight = 1.0;
  EXPECT_FALSE(tool_ik_action(assets_->robot, jacobian_, step, assets_->config.gains)
                   .isApprox(position_only, 1e-3));
}

}  // namespace
}  // namespace assistive_sim
