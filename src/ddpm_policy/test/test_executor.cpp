#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "ddpm_policy/executor.hpp"

namespace ddpm_policy {
namespace {

/// Plans action k = 100 * (plan number) + k and records the histories it was given.
class ScriptedPlanner : public ActionPlanner {
 public:
  explicit ScriptedPlanner(int horizon) : horizon_(horizon) {}
  int obs_dim() const override { return 1; }
  int action_dim() const override { return 1; }
  RowMatrix plan(const RowMatrix& obs_history, Rng& rng) override {
    histories.push_back(obs_history);
    draws.push_back(rng.next_u64());
    RowMatrix actions(horizon_, 1);
    for (int k = 0; k < horizon_; ++k) actions(k, 0) = 100.0f * plans_made + k;
    ++plans_made;
    return actions;
  }
  std::vector<RowMatrix> histories;
  std::vector<uint64_t> draws;
  int plans_made = 0;

 private:
  int horizon_;
};

Eigen::VectorXf observation(float value) {
  return Eigen::VectorXf::Constant(1, value);
}

TEST(RecedingHorizonExecutor, ExecutesTaActionsFromIndexToMinusOneThenReplans) {
  auto planner = std::make_shared<ScriptedPlanner>(16);
  RecedingHorizonExecutor executor(planner, ExecutionHorizon{2, 16, 8});
  executor.reset(1);
  for (int step = 0; step < 20; ++step) {
    const float action = executor.act(observation(static_cast<float>(step)))[0];
    const int plan = step / 8;
    EXPECT_EQ(action, 100.0f * plan + 1 + step % 8) << "step " << step;
    EXPECT_EQ(executor.plans(), plan + 1);
    EXPECT_EQ(executor.pending_actions(), 7 - step % 8);
  }
  EXPECT_EQ(executor.steps(), 20);
  ASSERT_EQ(planner->histories.size(), 3u);
  // First plan: the first observation repeated; later plans: the last To observations.
  EXPECT_EQ(planner->histories[0](0, 0), 0.0f);
  EXPECT_EQ(planner->histories[0](1, 0), 0.0f);
  EXPECT_EQ(planner->histories[1](0, 0), 7.0f);
  EXPECT_EQ(planner->histories[1](1, 0), 8.0f);
  EXPECT_EQ(planner->histories[2](0, 0), 15.0f);
  EXPECT_EQ(planner->histories[2](1, 0), 16.0f);
  EXPECT_EQ(executor.last_plan_history(), planner->histories[2]);
  EXPECT_EQ(executor.last_plan()(15, 0), 215.0f);
}

TEST(RecedingHorizonExecutor, TwoHundredStepEpisodeAtTenHertzPlansEveryTaSteps) {
  for (const ExecutionHorizon horizon : {ExecutionHorizon{2, 16, 8}, ExecutionHorizon{3, 5, 1},
                                         ExecutionHorizon{1, 8, 8}, ExecutionHorizon{4, 16, 13}}) {
    auto planner = std::make_shared<ScriptedPlanner>(horizon.horizon);
    RecedingHorizonExecutor executor(planner, horizon);
    executor.reset(0);
    for (int step = 0; step < 200; ++step) {
      const float action = executor.act(observation(static_cast<float>(step)))[0];
      const int plan = step / horizon.action_steps;
      ASSERT_EQ(action, 100.0f * plan + horizon.obs_steps - 1 + step % horizon.action_steps);
      const RowMatrix& history = planner->histories[plan];
      for (int k = 0; k < horizon.obs_steps; ++k) {
        const int observed = plan * horizon.action_steps - (horizon.obs_steps - 1) + k;
        ASSERT_EQ(history(k, 0), static_cast<float>(std::max(observed, 0)));
      }
    }
    EXPECT_EQ(executor.plans(), (200 + horizon.action_steps - 1) / horizon.action_steps);
  }
}

TEST(RecedingHorizonExecutor, ResetStartsAFreshEpisodeWithReproducibleRandomness) {
  auto planner = std::make_shared<ScriptedPlanner>(16);
  RecedingHorizonExecutor executor(planner, ExecutionHorizon{});
  executor.reset(42);
  for (int step = 0; step < 5; ++step) executor.act(observation(1.0f));
  executor.reset(42);
  EXPECT_EQ(executor.steps(), 0);
  EXPECT_EQ(executor.plans(), 0);
  EXPECT_EQ(executor.pending_actions(), 0);
  EXPECT_EQ(executor.last_plan().size(), 0);
  executor.act(observation(9.0f));
  EXPECT_EQ(planner->histories.back()(0, 0), 9.0f);
  EXPECT_EQ(planner->draws[0], planner->draws[1]);
}

TEST(RecedingHorizonExecutor, RejectsMisuseAndBadInput) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  auto planner = std::make_shared<ScriptedPlanner>(16);
  EXPECT_THAT(
      [&] {
        RecedingHorizonExecutor(planner, ExecutionHorizon{2, 16, 16});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("action_steps 16")));
  RecedingHorizonExecutor executor(planner, ExecutionHorizon{});
  EXPECT_THAT([&] { executor.act(observation(0.0f)); },
              ThrowsMessage<std::logic_error>(HasSubstr("before reset()")));
  executor.reset(0);
  EXPECT_THAT([&] { executor.act(Eigen::VectorXf::Zero(3)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("3 entries, expected 1")));
  EXPECT_THAT([&] { executor.act(observation(std::nanf(""))); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("NaN")));
  auto short_planner = std::make_shared<ScriptedPlanner>(4);
  RecedingHorizonExecutor mismatched(short_planner, ExecutionHorizon{});
  mismatched.reset(0);
  EXPECT_THAT([&] { mismatched.act(observation(0.0f)); },
              ThrowsMessage<std::logic_error>(HasSubstr("(4, 1) plan, expected (16, 1)")));
}

}  // namespace
}  // namespace ddpm_policy
