#include "assistive_sim/impairment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace assistive_sim {

std::vector<human_model::ImpairmentKind> all_impairments() {
  return {human_model::ImpairmentKind::kNone, human_model::ImpairmentKind::kLimits,
          human_model::ImpairmentKind::kWeakness, human_model::ImpairmentKind::kTremor};
}

EpisodeImpairment draw_episode_impairment(const HumanRig& rig,
                                          const std::vector<human_model::ImpairmentKind>& choices,
                                          const std::vector<int>& controllable_joints,
                                          std::mt19937_64& rng) {
  human_model::ImpairmentRequest request;
  request.choices = choices;
  request.controllable_joints = controllable_joints;
  EpisodeImpairment episode;
  episode.impairment = human_model::draw_impairment(request, rng);
  episode.limits = episode.impairment.kind == human_model::ImpairmentKind::kLimits
                       ? human_model::scaled_limits(rig.body, episode.impairment.limit_scale)
                       : rig.limits;
  return episode;
}

TremorMotion::TremorMotion(const EpisodeImpairment& impairment,
                           const human_model::Configuration& rest, double kp, int sub_steps)
    : impairment_(impairment.impairment), limits_(impairment.limits) {
  if (!(kp >= 0.0 && kp <= 1.0)) {
    throw std::invalid_argument("TremorMotion: kp: expected in [0, 1], got " + std::to_string(kp));
  }
  if (sub_steps < 1) {
    throw std::invalid_argument("TremorMotion: sub_steps: expected >= 1, got " +
                                std::to_string(sub_steps));
  }
  const std::vector<int>& joints = impairment_.tremor_joints;
  rest_.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) rest_[i] = rest.q[joints[i]];
  targets_ = rest_;
  closing_ = 1.0 - std::pow(1.0 - kp, sub_steps);
  active_ = impairment_.kind == human_model::ImpairmentKind::kTremor &&
            !impairment_.tremor_amplitudes.isZero(0.0) && closing_ > 0.0;
}

void TremorMotion::set_targets(long iteration) {
  if (!active_) return;
  targets_ = human_model::tremor_targets(impairment_, rest_, iteration);
  const std::vector<int>& joints = impairment_.tremor_joints;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    targets_[i] = std::clamp(targets_[i], limits_.lower[joints[i]], limits_.upper[joints[i]]);
  }
}

void TremorMotion::advance(human_model::Configuration& pose) const {
  if (!active_) return;
  const std::vector<int>& joints = impairment_.tremor_joints;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    double& q = pose.q[joints[i]];
    q = std::clamp(q + closing_ * (targets_[i] - q), limits_.lower[joints[i]],
                   limits_.upper[joints[i]]);
  }
}

void move_trembling_person(const TremorMotion& tremor, const HumanRig& rig,
                           human_model::Configuration& pose,
                           std::vector<Eigen::Isometry3d>& link_poses, StaticBody& body) {
  if (!tremor.active()) return;
  tremor.advance(pose);
  rig.link_poses(pose, link_poses);
  body.set_link_poses(link_poses);
}

}  // namespace assistive_sim
