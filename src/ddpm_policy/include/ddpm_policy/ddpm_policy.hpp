#pragma once
// ddpm_policy: a DDPM/DDIM diffusion-transformer policy with receding-horizon control.
// Include this header for everything, or the one-concept headers below.

// ---- Configuration ------------------------------------------------------------------------------
#include "ddpm_policy/config.hpp"
#include "ddpm_policy/config_fields.hpp"

// ---- Diffusion ----------------------------------------------------------------------------------
#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/random.hpp"
#include "ddpm_policy/sampler.hpp"

// ---- Data ---------------------------------------------------------------------------------------
#include "ddpm_policy/hdf5_trajectories.hpp"
#include "ddpm_policy/normalizer.hpp"
#include "ddpm_policy/trajectory.hpp"
#include "ddpm_policy/window_dataset.hpp"

// ---- Model, training, checkpoints ---------------------------------------------------------------
#include "ddpm_policy/checkpoint.hpp"
#include "ddpm_policy/diffusion_transformer.hpp"
#include "ddpm_policy/training.hpp"

// ---- The baseline: behaviour cloning without diffusion ------------------------------------------
#include "ddpm_policy/mlp_bc.hpp"

// ---- Control ------------------------------------------------------------------------------------
#include "ddpm_policy/diffusion_planner.hpp"
#include "ddpm_policy/executor.hpp"
