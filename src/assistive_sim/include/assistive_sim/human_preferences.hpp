#pragma once
// The human-preference score P of env.py (assistive_gym.md §1.7), weighted by config.ini
// [human_preferences], reported as separate reward terms. Shared by every task; each task says
// what the forces and speeds are (e.g. Feeding and Drinking: non-target force = robot + tool force
// on the person).
#include <vector>

#include "assistive_sim/task.hpp"

namespace assistive_sim {

/// config.ini [human_preferences] and env.py's force threshold.
struct HumanPreferenceWeights {
  double velocity_weight = 0.25;         // C_v
  double force_nontarget_weight = 0.01;  // C_f
  double high_forces_weight = 0.05;      // C_hf
  double food_hit_weight = 1.0;          // C_fd
  double food_velocities_weight = 1.0;   // C_fdv
  double high_pressures_weight = 0.01;   // C_p (ArmManipulation)
  double high_force_threshold = 10.0;    // N: the tool force counts only from here on
};

/// The measured quantities of one step.
struct HumanPreferenceInputs {
  double end_effector_speed = 0.0;  // m/s, world linear velocity of Jaco link 8
  double nontarget_force = 0.0;     // N, the task's non-target force on the person (>= 0)
  double tool_force = 0.0;          // N, tool force at the target
  double particle_hits = 0.0;       // <= 0: -1 per particle that hit the person (ParticleEvents)
  double particle_speeds = 0.0;     // m/s, sum of the speeds of particles reaching the mouth
};

/// Appends the five terms "preference_velocity", "preference_force_nontarget",
/// "preference_high_target_force", "preference_food_hit" and "preference_food_velocity".
void append_human_preference_terms(const HumanPreferenceWeights& weights,
                                   const HumanPreferenceInputs& inputs,
                                   std::vector<RewardTerm>& terms);

}  // namespace assistive_sim
