#include "assistive_sim/scripted_bed_bathing_controller.hpp"

#include <algorithm>
#include <cmath>
#include <human_model/joint_index.hpp>
#include <stdexcept>
#include <string>
#include <variant>

#include "assistive_sim/props.hpp"
#include "assistive_sim/tool_ik_step.hpp"

namespace assistive_sim {

namespace {

using Obs = BedBathingObservation;

double capsule_radius(const human_model::Body& body, int link) {
  return std::get<human_model::Capsule>(body.links[link].shapes.front().geometry).radius;
}

// The person of the episode, told apart by the length of the upper arm in the observation: the
// rig whose shoulder-to-elbow distance is nearer.
const human_model::Body& person_of(const HumanRigs& humans, double upper_arm_length) {
  const auto length = [](const human_model::Body& body) {
    return body.joints[human_model::joint::kRightElbow].origin.norm();
  };
  const human_model::Body& male = humans.rigs[0].body;
  const human_model::Body& female = humans.rigs[1].body;
  return std::abs(length(male) - upper_arm_length) <= std::abs(length(female) - upper_arm_length)
             ? male
             : female;
}

}  // namespace

ScriptedBedBathingController::ScriptedBedBathingController(
    std::shared_ptr<const BedBathingAssets> assets, const ScriptedBedBathingConfig& config)
    : assets_(std::move(assets)),
      config_(config),
      data_(assets_->robot.kinematics),
      q_(assets_->robot.nominal_kinematics_q()),
      cloth_face_(props::wiper_cloth_frame() *
                  Eigen::Vector3d(0, 0, -props::wiper_cloth().collision.front().box_size.z() / 2)) {
  if (config_.joint_weights.size() != 7) {
    throw std::invalid_argument(
        "ScriptedBedBathingController: joint_weights must have 7 entries (got " +
        std::to_string(config_.joint_weights.size()) + ")");
  }
}

void ScriptedBedBathingController::reset() {
  stroke_ = 0;
  approaching_ = true;
  approach_step_ = 0;
  started_ = false;
}

Eigen::VectorXd ScriptedBedBathingController::act(const Eigen::VectorXd& observation) {
  const RobotRig& rig = assets_->robot;
  const jaco_model::Matrix6Xd& jacobian =
      tool_jacobian_at_observation(rig, observation, JointsInObservation{Obs::kSize, Obs::kJoints},
                                   "ScriptedBedBathingController", q_, data_);
  if (stroke_ >= config_.strokes.size()) return Eigen::VectorXd::Zero(7);  // every stroke done

  // Everything in the robot base frame.
  const Eigen::Vector3d shoulder = observation.segment<3>(Obs::kShoulder);
  const Eigen::Vector3d elbow = observation.segment<3>(Obs::kElbow);
  const Eigen::Vector3d wrist = observation.segment<3>(Obs::kWrist);
  const human_model::Body& person = person_of(assets_->humans, (elbow - shoulder).norm());
  const WipeStroke& stroke = config_.strokes[stroke_];
  const bool upper = stroke.segment == WipeStroke::Segment::kUpperArm;
  const Eigen::Vector3d origin = upper ? shoulder : elbow;
  const Eigen::Vector3d segment = upper ? elbow - shoulder : wrist - elbow;
  const Eigen::Vector3d axis = segment.normalized();
  const double radius = capsule_radius(
      person, upper ? human_model::link::kRightUpperArm : human_model::link::kRightForearm);
  const double from = upper ? config_.upper_arm_from : config_.forearm_from;
  const double to = upper ? segment.norm() - config_.upper_arm_to_margin
                          : config_.forearm_to_share * segment.norm();
  const double start = stroke.outward ? from : to, end = stroke.outward ? to : from;
  if (!started_) {
    along_ = start;
    approaching_ = approaching_ || stroke.approach;
    approach_step_ = 0;
    started_ = true;
  }

  const Eigen::Vector3d up = rig.base.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_across = (up - up.dot(axis) * axis).normalized();
  const Eigen::Vector3d normal =
      std::cos(stroke.angle) * up_across + std::sin(stroke.angle) * axis.cross(up_across);
  const Eigen::Vector3d wanted =
      origin + along_ * axis + (radius + (approaching_ ? config_.hover : -config_.press)) * normal;

  const Eigen::Isometry3d& tool = data_.frame_poses[rig.tool_frame];
  const Eigen::Vector3d face = tool * cloth_face_;
  ToolIkStep step;
  step.point_offset = face - tool.translation();
  step.position_error = wanted - face;
  const double error = step.position_error.norm();
  if (error > config_.max_step) step.position_error *= config_.max_step / error;
  // The cloth facing the limb (tool z along the outward normal), its long side (x) along it.
  Eigen::Matrix3d facing;
  facing.col(2) = normal;
  facing.col(0) = axis.dot(tool.linear().col(0)) < 0.0 ? Eigen::Vector3d(-axis) : axis;
  facing.col(1) = normal.cross(facing.col(0));
  const Eigen::AngleAxisd turn(facing * tool.linear().transpose());
  step.rotation_error = std::min(turn.angle(), config_.max_turn) * turn.axis();
  step.free_axis = normal;
  step.damping = config_.damping;
  step.rotation_weight = config_.rotation_weight;
  step.joint_weights = Eigen::Map<const Eigen::VectorXd>(config_.joint_weights.data(), 7);
  RobotGains gains = assets_->config.gains;
  gains.action_multiplier *= config_.motor_response;
  const Eigen::VectorXd action = tool_ik_action(rig, jacobian, step, gains);

  // Advance: an approach ends once reached (or timed out); a stroke slides on to its end.
  if (approaching_) {
    if (error < config_.reached || ++approach_step_ > config_.approach_steps) {
      approaching_ = false;
    }
  } else {
    along_ += stroke.outward ? config_.speed : -config_.speed;
    if (stroke.outward ? along_ >= end : along_ <= end) {
      ++stroke_;
      started_ = false;
    }
  }
  return action;
}

}  // namespace assistive_sim
