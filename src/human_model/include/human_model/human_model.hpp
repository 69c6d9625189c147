#pragma once
// human_model: the person of Assistive Gym's four tasks as a parametric body.

// ---- description (built once, shared read-only) ----
#include "human_model/bathing_targets.hpp"
#include "human_model/body.hpp"
#include "human_model/body_params.hpp"
#include "human_model/joint_index.hpp"
#include "human_model/self_collision.hpp"
#include "human_model/shape_inertia.hpp"

// ---- URDF and files ----
#include "human_model/export_files.hpp"
#include "human_model/urdf_export.hpp"

// ---- state: kinematics, limits, poses, impairments ----
#include "human_model/impairment.hpp"
#include "human_model/joint_limits.hpp"
#include "human_model/kinematics.hpp"
#include "human_model/pose.hpp"
