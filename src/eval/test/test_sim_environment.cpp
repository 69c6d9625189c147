#include <gtest/gtest.h>

#include "assistive_sim/bed_bathing_task.hpp"
#include "eval/sim_environment.hpp"

namespace {

// The names of the counters one step of `task` reports.
std::vector<std::string> counter_names(const std::string& task) {
  eval::SimEnvironment environment(assistive_sim::Env::make(task));
  environment.reset(5);
  const eval::StepOutcome outcome =
      environment.step(Eigen::VectorXd::Zero(environment.env().action_size()));
  std::vector<std::string> names;
  for (const auto& [name, value] : outcome.task_counters) names.push_back(name);
  return names;
}

TEST(SimEnvironment, ReportsEachTasksOwnCounters) {
  EXPECT_EQ(counter_names("feeding"), (std::vector<std::string>{"food_in_mouth", "food_spilled"}));
  EXPECT_EQ(counter_names("drinking"),
            (std::vector<std::string>{"water_in_cup", "water_in_mouth", "water_spilled"}));
  EXPECT_EQ(counter_names("bed_bathing"), (std::vector<std::string>{"targets", "targets_cleaned"}));
  EXPECT_EQ(counter_names("arm_manipulation"), (std::vector<std::string>{"best_score"}));
}

TEST(SimEnvironment, CountersAreTheTasksValues) {
  eval::SimEnvironment environment(assistive_sim::Env::make("bed_bathing"));
  environment.reset(5);
  const eval::StepOutcome outcome = environment.step(Eigen::VectorXd::Zero(7));
  const auto& task = dynamic_cast<const assistive_sim::BedBathingTask&>(environment.env().task());
  EXPECT_EQ(outcome.task_counters.at("targets"), static_cast<double>(task.targets().size()));
  EXPECT_EQ(outcome.task_counters.at("targets_cleaned"), task.cleaned_count());
}

TEST(SimEnvironment, RewardTermsAddUpToTheReward) {
  for (const std::string task : {"feeding", "bed_bathing"}) {
    eval::SimEnvironment environment(assistive_sim::Env::make(task));
    environment.reset(5);
    for (int step = 0; step < 3; ++step) {
      const eval::StepOutcome outcome =
          environment.step(Eigen::VectorXd::Constant(environment.env().action_size(), 0.5));
      ASSERT_FALSE(outcome.reward_terms.empty()) << task;
      double sum = 0.0;
      for (const auto& [name, value] : outcome.reward_terms) sum += value;
      EXPECT_NEAR(sum, outcome.reward, 1e-9) << task << " step " << step;
    }
  }
}

}  // namespace
