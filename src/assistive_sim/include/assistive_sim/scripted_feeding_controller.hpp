#pragma once
// A scripted Feeding policy that proves the task is solvable: from the observation alone it
// carries the spoon, kept at its start orientation (level), first to a point in front of the
// face and then into the mouth, by damped least-squares IK steps on jaco_model's Jacobian
// (tool_ik_step.hpp).
#include <jaco_model/data.hpp>
#include <memory>

#include "assistive_sim/feeding_task.hpp"
#include "assistive_sim/scripted_controller.hpp"

namespace assistive_sim {

struct ScriptedFeedingConfig {
  double approach_distance = 0.08;  // m, in front of the mouth along the face normal
  double switch_distance = 0.02;    // m, to the approach point before going in
  double insertion = 0.005;         // m, aim this far past the mouth point
  // rad the spoon tips toward the face once at the mouth, so the food rolls off its front: the
  // face stands where the mouth is (human_model's face) and stops the spoon at the lips.
  double tip = 0.2;
  double food_height = 0.008;  // m, food centre above the bowl floor
  double max_step = 0.05;      // m, largest Cartesian correction asked per step
  double damping = 0.05;       // DLS damping lambda
};

class ScriptedFeedingController final : public ScriptedController {
 public:
  explicit ScriptedFeedingController(std::shared_ptr<const FeedingAssets> assets,
                                     const ScriptedFeedingConfig& config = {});
  /// Starts an episode (forgets the phase and the reference orientation).
  void reset() override;
  /// The 7-d action for a 25-d Feeding observation.
  Eigen::VectorXd act(const Eigen::VectorXd& observation) override;

 private:
  std::shared_ptr<const FeedingAssets> assets_;
  ScriptedFeedingConfig config_;
  jaco_model::Data data_;
  Eigen::VectorXd q_;  // (nq)
  bool approached_ = false;
  bool has_reference_ = false;
  Eigen::Matrix3d reference_orientation_ = Eigen::Matrix3d::Identity();
};

}  // namespace assistive_sim
