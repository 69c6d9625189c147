#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "assistive_sim/env.hpp"

namespace assistive_sim {
namespace {

/// A task whose observation is the step count and whose success fires at `success_step`.
class CountingTask final : public Task {
 public:
  explicit CountingTask(int success_step) : success_step_(success_step) {}
  const std::string& name() const override { return name_; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 2; }
  void reset(std::uint64_t, Eigen::VectorXd& observation) override {
    count_ = 0;
    observation = Eigen::VectorXd::Zero(1);
  }
  double step(const Eigen::VectorXd&, Eigen::VectorXd& observation, StepInfo& info) override {
    ++count_;
    observation = Eigen::VectorXd::Constant(1, count_);
    info.success = count_ >= success_step_;
    return 1.0;
  }

 private:
  std::string name_ = "counting";
  int success_step_;
  int count_ = 0;
};

TEST(Env, TerminatesOnSuccessOnlyWhenTheFlagIsSet) {
  EnvConfig paper;
  paper.max_steps = 10;
  Env env(std::make_unique<CountingTask>(3), paper);
  env.reset(1);
  StepResult r;
  env.step(Eigen::VectorXd::Zero(2), r);
  env.step(Eigen::VectorXd::Zero(2), r);
  EXPECT_FALSE(r.terminated || r.truncated);
  env.step(Eigen::VectorXd::Zero(2), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);

  EnvConfig original = paper;
  original.terminate_on_success = false;
  Env env2(std::make_unique<CountingTask>(3), original);
  env2.reset(1);
  for (int i = 0; i < 9; ++i) {
    env2.step(Eigen::VectorXd::Zero(2), r);
    EXPECT_FALSE(r.terminated || r.truncated) << "step " << i;
  }
  env2.step(Eigen::VectorXd::Zero(2), r);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_TRUE(r.info.success);
}

TEST(Env, BadActionsAreRejectedAndLeaveTheEpisodeUnchanged) {
  Env env(std::make_unique<CountingTask>(100));
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(2)), std::logic_error);
  env.reset(1);
  EXPECT_THAT(
      [&] { env.step(Eigen::VectorXd::Zero(3)); },
      testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("expected 2, got 3")));
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(2);
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { env.step(bad); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("action[1]")));
  bad[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(env.step(bad), std::invalid_argument);
  EXPECT_EQ(env.elapsed_steps(), 0);
  const StepResult r = env.step(Eigen::VectorXd::Zero(2));
  EXPECT_EQ(r.observation[0], 1.0);  // the rejected calls did not advance the task
}

TEST(Env, UnknownTaskNamesListTheRegisteredTasks) {
  EXPECT_THAT([] { task_factory("juggling"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("feeding")));
  EXPECT_THAT(registered_tasks(), testing::Contains("feeding"));
}

TEST(Env, BoundsFollowAssistiveGym) {
  Env env(std::make_unique<CountingTask>(1));
  EXPECT_EQ(env.action_bounds().low[0], -1.0);
  EXPECT_EQ(env.action_bounds().high[1], 1.0);
  EXPECT_EQ(env.observation_bounds().high[0], 1e9);
}

}  // namespace
}  // namespace assistive_sim
