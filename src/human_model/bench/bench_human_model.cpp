// Times the calls a simulator makes: building the body and its URDF once, and forward kinematics
// plus world landmarks and bathing targets on every physics sub-step. One JSON object per line.
#include <chrono>
#include <cstdio>
#include <random>

#include "human_model/human_model.hpp"

namespace {

template <typename F>
double seconds_per_call(int calls, F&& f) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i) f(i);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls;
}

}  // namespace

int main() {
  using namespace human_model;
  for (Sex sex : {Sex::kMale, Sex::kFemale}) {
    const BodyParams params{sex, 1.0, 1.0};
    double sink = 0.0;
    const double build = seconds_per_call(200, [&](int) { sink += build_body(params).total_mass; });
    const Body body = build_body(params);
    const double urdf = seconds_per_call(200, [&](int) { sink += to_urdf(body).size(); });

    std::mt19937_64 rng(1);
    const JointLimits limits = nominal_limits(body);
    std::vector<Configuration> poses;
    for (int i = 0; i < 64; ++i) poses.push_back(seated_wheelchair_pose(body, limits, rng));
    Data data(body);
    std::vector<Eigen::Vector3d> targets;
    const int steps = 200000;
    const double fk = seconds_per_call(steps, [&](int i) {
      forward_kinematics(body, data, poses[i % poses.size()]);
      sink += data.frame(link::kHead).translation().z();
    });
    const double fk_targets = seconds_per_call(steps, [&](int i) {
      forward_kinematics(body, data, poses[i % poses.size()]);
      sink += landmark_position(body, data, Landmark::kMouth).z();
      bathing_targets_world(body, data, targets);
      sink += targets.back().z();
    });
    std::printf(
        "{\"bench\":\"human_model\",\"sex\":\"%s\",\"build_body_us\":%.2f,\"to_urdf_us\":%.2f,"
        "\"forward_kinematics_us\":%.3f,\"fk_mouth_and_%zu_targets_us\":%.3f,\"checksum\":%.3g}\n",
        to_string(sex), build * 1e6, urdf * 1e6, fk * 1e6, body.bathing_targets.size(),
        fk_targets * 1e6, sink);
  }
  return 0;
}
