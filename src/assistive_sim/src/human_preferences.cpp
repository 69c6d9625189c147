#include "assistive_sim/human_preferences.hpp"

namespace assistive_sim {

void append_human_preference_terms(const HumanPreferenceWeights& w, const HumanPreferenceInputs& in,
                                   std::vector<RewardTerm>& terms) {
  const double high_force = in.tool_force < w.high_force_threshold ? 0.0 : -in.tool_force;
  terms.push_back({"preference_velocity", -w.velocity_weight * in.end_effector_speed});
  terms.push_back({"preference_force_nontarget", -w.force_nontarget_weight * in.nontarget_force});
  terms.push_back({"preference_high_target_force", w.high_forces_weight * high_force});
  terms.push_back({"preference_food_hit", w.food_hit_weight * in.particle_hits});
  terms.push_back({"preference_food_velocity", -w.food_velocities_weight * in.particle_speeds});
}

}  // namespace assistive_sim
