#pragma once
// A scripted Bed Bathing policy: from the observation alone it wipes the supine person's right
// arm in strokes along it, the cloth pressed onto the limb at a few fixed angles around it (upper
// arm and forearm, out and back), by damped least-squares steps on jaco_model's Jacobian
// (tool_ik_step.hpp). The cloth's position comes first: its orientation (cloth facing the limb,
// long side along it) is asked for with a low weight, and the elbow and the wrist hinge are all
// but held, because the arm lies near the edge of the Jaco's reach. It cleans on average most of
// the targets success needs, but reaches the 30 % on fewer than half of the seeds (README, Scripted
// controllers).
#include <jaco_model/data.hpp>
#include <memory>
#include <vector>

#include "assistive_sim/bed_bathing_task.hpp"
#include "assistive_sim/scripted_controller.hpp"

namespace assistive_sim {

/// One stroke of the cloth along a limb segment.
struct WipeStroke {
  enum class Segment { kUpperArm, kForearm };
  Segment segment = Segment::kUpperArm;
  /// rad about the segment's axis (shoulder to elbow, elbow to wrist) from the upward direction,
  /// positive by the right-hand rule about that axis: the wiped side is cos(a) up + sin(a) (axis x
  /// up), up taken perpendicular to the axis.
  double angle = 0.0;
  bool outward = true;    // from the shoulder (elbow) toward the elbow (wrist), else back
  bool approach = false;  // first hover above the stroke's start and settle there
};

struct ScriptedBedBathingConfig {
  // The first stroke always starts with an approach.
  std::vector<WipeStroke> strokes = {{WipeStroke::Segment::kUpperArm, 0.6, true, true},
                                     {WipeStroke::Segment::kForearm, 0.6, true, false},
                                     {WipeStroke::Segment::kForearm, -0.6, false, true},
                                     {WipeStroke::Segment::kUpperArm, -0.6, false, false},
                                     {WipeStroke::Segment::kUpperArm, -1.0, true, true},
                                     {WipeStroke::Segment::kForearm, -1.0, true, false},
                                     {WipeStroke::Segment::kForearm, 0.2, false, true},
                                     {WipeStroke::Segment::kUpperArm, 0.2, false, false}};
  double speed = 0.013;               // m per step along the limb
  double hover = 0.03;                // m above the surface while approaching
  double press = 0.01;                // m the cloth's face is asked into the surface while wiping
  double upper_arm_from = 0.03;       // m past the shoulder
  double upper_arm_to_margin = 0.02;  // m short of the elbow
  double forearm_from = 0.02;         // m past the elbow
  double forearm_to_share = 0.8;      // of the forearm (the hip overhangs the wrist end)
  double reached = 0.015;             // m, an approach ends this close to its point ...
  int approach_steps = 20;            // ... or after this many steps
  double max_step = 0.08;             // m, largest Cartesian correction asked per step
  double max_turn = 0.3;              // rad, largest rotation asked per step
  double rotation_weight = 0.3;       // of the orientation rows (ToolIkStep)
  // Weight of each Jaco joint in the steps (ToolIkStep::joint_weights): the elbow (joint 4) and
  // the wrist hinge (joint 6), which start within 0.4 rad of their upper limits, are all but held.
  std::vector<double> joint_weights = {1, 1, 1, 0.05, 1, 0.05, 1};
  double damping = 0.05;        // DLS damping lambda
  double motor_response = 0.5;  // share of a target delta asked per step
};

class ScriptedBedBathingController final : public ScriptedController {
 public:
  /// Throws std::invalid_argument unless config.joint_weights has 7 entries.
  explicit ScriptedBedBathingController(std::shared_ptr<const BedBathingAssets> assets,
                                        const ScriptedBedBathingConfig& config = {});
  /// Starts an episode (back to the first stroke's approach).
  void reset() override;
  /// The 7-d action for a 24-d Bed Bathing observation.
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  std::shared_ptr<const BedBathingAssets> assets_;
  ScriptedBedBathingConfig config_;
  jaco_model::Data data_;
  Eigen::VectorXd q_;           // (nq)
  Eigen::Vector3d cloth_face_;  // centre of the cloth's wiping face, tool frame
  std::size_t stroke_ = 0;
  bool approaching_ = true;
  int approach_step_ = 0;
  double along_ = 0.0;  // m, the stroke's point along its segment
  bool started_ = false;
};

}  // namespace assistive_sim
