#pragma once
// ppo: Proximal Policy Optimization on nn_core. Include this header for everything, or the
// one-concept headers below.

// ---- Environments -------------------------------------------------------------------------------
#include "ppo/bundled_envs.hpp"
#include "ppo/env.hpp"
#include "ppo/pendulum.hpp"
#include "ppo/point_reach.hpp"

// ---- Vectorised rollouts and trajectories -------------------------------------------------------
#include "ppo/episode_recorder.hpp"
#include "ppo/thread_pool.hpp"
#include "ppo/trajectory.hpp"
#include "ppo/vector_env.hpp"

// ---- Normalisation, GAE and the loss ------------------------------------------------------------
#include "ppo/gae.hpp"
#include "ppo/observation_normalizer.hpp"
#include "ppo/ppo_loss.hpp"
#include "ppo/reward_scaler.hpp"
#include "ppo/rollout_buffer.hpp"
#include "ppo/running_mean_std.hpp"

// ---- Networks, policy and evaluation ------------------------------------------------------------
#include "ppo/actor_critic.hpp"
#include "ppo/evaluate.hpp"
#include "ppo/policy.hpp"

// ---- Training -----------------------------------------------------------------------------------
#include "ppo/config.hpp"
#include "ppo/seeding.hpp"
#include "ppo/trainer.hpp"
#include "ppo/training_log.hpp"
#include "ppo/update_stats.hpp"
