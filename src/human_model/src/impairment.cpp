#include "human_model/impairment.hpp"

#include <algorithm>
#include <stdexcept>

#include "angles.hpp"
#include "human_model/joint_index.hpp"
#include "uniform.hpp"

namespace human_model {
const char* to_string(ImpairmentKind kind) {
  switch (kind) {
    case ImpairmentKind::kNone:
      return "none";
    case ImpairmentKind::kLimits:
      return "limits";
    case ImpairmentKind::kWeakness:
      return "weakness";
    case ImpairmentKind::kTremor:
      return "tremor";
  }
  return "unknown";
}

ImpairmentKind parse_impairment_kind(const std::string& text, const std::string& field) {
  for (ImpairmentKind kind : {ImpairmentKind::kNone, ImpairmentKind::kLimits,
                              ImpairmentKind::kWeakness, ImpairmentKind::kTremor}) {
    if (text == to_string(kind)) return kind;
  }
  throw std::invalid_argument(field + ": expected none, limits, weakness or tremor (got '" + text +
                              "')");
}

Impairment draw_impairment(const ImpairmentRequest& request, std::mt19937_64& rng) {
  if (request.choices.empty()) {
    throw std::invalid_argument("draw_impairment: ImpairmentRequest.choices is empty");
  }
  for (int j : request.controllable_joints) {
    if (j < 0 || j >= kNumJoints) {
      throw std::invalid_argument("draw_impairment: controllable joint " + std::to_string(j) +
                                  " outside [0, " + std::to_string(kNumJoints) + ")");
    }
  }
  Impairment impairment;
  impairment.kind = request.choices[uniform_index(rng, static_cast<int>(request.choices.size()))];
  impairment.tremor_joints = request.controllable_joints;
  const int n = static_cast<int>(request.controllable_joints.size());
  impairment.tremor_amplitudes = Eigen::VectorXd::Zero(n);
  switch (impairment.kind) {
    case ImpairmentKind::kNone:
      break;
    case ImpairmentKind::kLimits:
      impairment.limit_scale = uniform(rng, 0.5, 1.0);
      break;
    case ImpairmentKind::kWeakness:
      impairment.strength = uniform(rng, 0.25, 1.0);
      break;
    case ImpairmentKind::kTremor: {
      const auto& joints = request.controllable_joints;
      const bool head = std::find(joints.begin(), joints.end(), joint::kHeadZ) != joints.end();
      const double amplitude = deg(head ? 20.0 : 10.0);
      for (int i = 0; i < n; ++i)
        impairment.tremor_amplitudes[i] = uniform(rng, -amplitude, amplitude);
      break;
    }
  }
  return impairment;
}

Eigen::VectorXd tremor_targets(const Impairment& impairment, const Eigen::VectorXd& rest_targets,
                               long iteration) {
  if (rest_targets.size() != impairment.tremor_amplitudes.size()) {
    throw std::invalid_argument("tremor_targets: rest_targets: wrong size: expected " +
                                std::to_string(impairment.tremor_amplitudes.size()) +
                                " (tremor joints), got " + std::to_string(rest_targets.size()));
  }
  const double sign = iteration % 2 == 0 ? 1.0 : -1.0;
  return rest_targets + sign * impairment.tremor_amplitudes;
}

}  // namespace human_model
