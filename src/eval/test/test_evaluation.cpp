#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <stdexcept>

#include "eval/evaluation.hpp"
#include "toy_environment.hpp"

namespace {

using eval::test::NoisyProportionalPolicy;
using eval::test::ReachEnvironment;

eval::EnvironmentFactory reach() {
  return [] { return std::make_unique<ReachEnvironment>(); };
}

eval::NamedPolicy noisy(const std::string& name, double gain, double noise) {
  return {name, [=] { return std::make_unique<NoisyProportionalPolicy>(gain, noise); }};
}

// Records every seed it is reset with, to prove the pairing.
class SeedRecorder : public eval::Policy {
 public:
  SeedRecorder(std::mutex& mutex, std::multiset<std::uint64_t>& seeds)
      : mutex_(mutex), seeds_(seeds) {}
  void reset(std::uint64_t seed) override {
    std::lock_guard<std::mutex> lock(mutex_);
    seeds_.insert(seed);
  }
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override { return -observation; }

 private:
  std::mutex& mutex_;
  std::multiset<std::uint64_t>& seeds_;
};

TEST(Evaluate, RunsEveryPolicyOnExactlyTheRequestedSeeds) {
  std::mutex mutex;
  std::multiset<std::uint64_t> first_seeds, second_seeds;
  eval::EvalRequest request;
  request.seeds = {11, 3, 97, 42, 5};
  request.num_threads = 2;
  const eval::EvalReport report = eval::evaluate(
      reach(),
      {{"first", [&] { return std::make_unique<SeedRecorder>(mutex, first_seeds); }},
       {"second", [&] { return std::make_unique<SeedRecorder>(mutex, second_seeds); }}},
      request);
  const std::multiset<std::uint64_t> expected(request.seeds.begin(), request.seeds.end());
  EXPECT_EQ(first_seeds, expected);
  EXPECT_EQ(second_seeds, expected);
  ASSERT_EQ(report.policy_names, (std::vector<std::string>{"first", "second"}));
  for (const auto& episodes : report.episodes) {
    ASSERT_EQ(episodes.size(), request.seeds.size());
    for (std::size_t i = 0; i < episodes.size(); ++i) EXPECT_EQ(episodes[i].seed, request.seeds[i]);
  }
}

TEST(Evaluate, GivesTheSameEpisodesForAnyNumberOfThreads) {
  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(100, 40);
  const std::vector<eval::NamedPolicy> policies = {noisy("noisy", 0.5, 0.3)};
  request.num_threads = 1;
  const eval::EvalReport serial = eval::evaluate(reach(), policies, request);
  request.num_threads = 4;
  const eval::EvalReport parallel = eval::evaluate(reach(), policies, request);
  for (std::size_t i = 0; i < request.seeds.size(); ++i) {
    EXPECT_EQ(serial.episodes[0][i].episode_return, parallel.episodes[0][i].episode_return);
    EXPECT_EQ(serial.episodes[0][i].success, parallel.episodes[0][i].success);
    EXPECT_EQ(serial.episodes[0][i].length, parallel.episodes[0][i].length);
  }
}

TEST(Evaluate, SeparatesAGoodControllerFromANoisyOne) {
  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(0, 60);
  request.num_threads = 2;
  const eval::EvalReport report =
      eval::evaluate(reach(), {noisy("good", 0.5, 0.0), noisy("noisy", 0.5, 2.0)}, request);
  int good = 0, bad = 0;
  for (const auto& e : report.of("good")) good += e.success;
  for (const auto& e : report.of("noisy")) bad += e.success;
  EXPECT_EQ(good, 60);
  EXPECT_LT(bad, 60);
}

TEST(Evaluate, ReportsProgressForEveryEpisode) {
  eval::EvalRequest request;
  request.seeds = eval::consecutive_seeds(0, 7);
  request.num_threads = 3;
  std::vector<std::size_t> finished;
  request.on_episode_done = [&](const std::string& name, std::size_t done, std::size_t total) {
    EXPECT_EQ(name, "good");
    EXPECT_EQ(total, 7u);
    finished.push_back(done);
  };
  eval::evaluate(reach(), {noisy("good", 0.5, 0.0)}, request);
  EXPECT_EQ(finished, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(Evaluate, RejectsBadRequests) {
  eval::EvalRequest request;
  EXPECT_THAT([&] { eval::evaluate(reach(), {noisy("a", 1, 0)}, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("seeds")));
  request.seeds = {1, 2, 1};
  EXPECT_THAT([&] { eval::evaluate(reach(), {noisy("a", 1, 0)}, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("distinct")));
  request.seeds = {1, 2};
  EXPECT_THAT(
      [&] {
        eval::evaluate(reach(), {noisy("a", 1, 0), noisy("a", 2, 0)}, request);
      },
      testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("duplicate")));
  request.num_threads = 0;
  EXPECT_THAT([&] { eval::evaluate(reach(), {noisy("a", 1, 0)}, request); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("num_threads")));
  EXPECT_THAT([] { eval::EvalReport().of("missing"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("missing")));
}

}  // namespace
