// Kinematics timings of the j2s7s300, one JSON object per line:
//   fk_all_links, frame_jacobian   ns per call over random configurations
//   ik_random_pose                 IK of FK(random q) from a fixed seed pose
//   ik_reset_pose                  each task's reset-pose IK (target + U(+-0.05)), as Assistive
//                                  Gym runs it with up to 1000 PyBullet restarts per reset
// Usage: jaco_model_bench [--samples N] [--seed S]

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "jaco_model/jaco_model.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using jaco_model::Data;
using jaco_model::Model;

double elapsed_ns(Clock::time_point start) {
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

struct IkStatistics {
  std::vector<double> microseconds;
  int successes = 0;
  long attempts = 0;
};

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(fraction * (values.size() - 1))];
}

void print_ik(const std::string& name, const std::string& task, const IkStatistics& stats,
              const jaco_model::IkRequest& request) {
  const double n = static_cast<double>(stats.microseconds.size());
  std::printf(
      "{\"bench\":\"jaco_model\",\"case\":\"%s\",\"task\":\"%s\",\"samples\":%d,"
      "\"median_us\":%.2f,\"p95_us\":%.2f,\"max_us\":%.2f,\"success_rate\":%.4f,"
      "\"mean_attempts\":%.2f,\"position_tolerance_m\":%g,\"orientation_tolerance_rad\":%g,"
      "\"max_attempts\":%d,\"max_iterations\":%d}\n",
      name.c_str(), task.c_str(), static_cast<int>(n), percentile(stats.microseconds, 0.5),
      percentile(stats.microseconds, 0.95), percentile(stats.microseconds, 1.0),
      stats.successes / n, stats.attempts / n, request.position_tolerance,
      request.orientation_tolerance, request.max_attempts, request.max_iterations);
}

IkStatistics time_ik(const Model& model, Data& data, jaco_model::IkRequest& request,
                     const std::vector<Eigen::Isometry3d>& targets) {
  IkStatistics stats;
  jaco_model::IkResult result;
  for (size_t i = 0; i < targets.size(); ++i) {
    request.target = targets[i];
    request.seed = 1001 + i;
    const Clock::time_point start = Clock::now();
    stats.successes += jaco_model::solve_ik(model, data, request, result);
    stats.microseconds.push_back(elapsed_ns(start) / 1000.0);
    stats.attempts += result.attempts;
  }
  return stats;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int samples = 1000;
    std::uint64_t seed = 1001;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
        samples = std::stoi(argv[++i]);
      } else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
        seed = std::stoull(argv[++i]);
      } else {
        throw std::invalid_argument(std::string("unknown argument '") + argv[i] +
                                    "'; usage: jaco_model_bench [--samples N] [--seed S]");
      }
    }
    if (samples < 1) throw std::invalid_argument("--samples must be >= 1");
    const Model model = jaco_model::jaco::load_jaco_model();
    Data data(model);
    std::mt19937_64 rng(seed);
    const int end_effector = model.frame_id(jaco_model::jaco::kEndEffectorLink);

    const int calls = 100 * samples;
    std::vector<Eigen::VectorXd> configurations;
    for (int i = 0; i < samples; ++i)
      configurations.push_back(jaco_model::random_configuration(model, rng));
    double checksum = 0.0;
    Clock::time_point start = Clock::now();
    for (int i = 0; i < calls; ++i)
      checksum += jaco_model::forward_kinematics(model, data, configurations[i % samples])
                      .back()
                      .translation()
                      .x();
    std::printf(
        "{\"bench\":\"jaco_model\",\"case\":\"fk_all_links\",\"links\":%d,\"calls\":%d,"
        "\"ns_per_call\":%.1f}\n",
        model.link_count(), calls, elapsed_ns(start) / calls);
    start = Clock::now();
    for (int i = 0; i < calls; ++i)
      checksum +=
          jaco_model::frame_jacobian(model, data, configurations[i % samples], end_effector)(0, 0);
    std::printf(
        "{\"bench\":\"jaco_model\",\"case\":\"frame_jacobian\",\"frame\":\"%s\","
        "\"calls\":%d,\"ns_per_call\":%.1f,\"includes_fk\":true}\n",
        jaco_model::jaco::kEndEffectorLink, calls, elapsed_ns(start) / calls);

    jaco_model::IkRequest request;
    request.frame = end_effector;
    request.q_seed = Eigen::VectorXd::Zero(model.nq);
    std::vector<Eigen::Isometry3d> targets;
    for (int i = 0; i < samples; ++i) {
      jaco_model::forward_kinematics(model, data, jaco_model::random_configuration(model, rng));
      targets.push_back(jaco_model::frame_pose(model, data, end_effector));
    }
    print_ik("ik_random_pose", "none", time_ik(model, data, request, targets), request);

    using jaco_model::jaco::Task;
    const std::pair<Task, const char*> tasks[] = {{Task::kFeeding, "feeding"},
                                                  {Task::kDrinking, "drinking"},
                                                  {Task::kBedBathing, "bed_bathing"},
                                                  {Task::kArmManipulation, "arm_manipulation"}};
    for (const auto& [task, task_name] : tasks) {
      const jaco_model::jaco::TaskPlacement& placement = jaco_model::jaco::task_placement(task);
      const Eigen::Isometry3d world_to_base = placement.base_pose().inverse();
      std::uniform_real_distribution<double> jitter(-0.05, 0.05);
      targets.clear();
      for (int i = 0; i < samples; ++i) {
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.linear() = jaco_model::jaco::rpy_matrix(placement.ee_rpy);
        target.translation() =
            placement.ee_target + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
        targets.push_back(world_to_base * target);
      }
      print_ik("ik_reset_pose", task_name, time_ik(model, data, request, targets), request);
    }
    std::fprintf(stderr, "checksum %g\n", checksum);
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
