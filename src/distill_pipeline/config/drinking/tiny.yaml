# Drinking, tiny: the end-to-end smoke test (every stage, well under 2 minutes). Its numbers mean
# nothing; the fields not commented here keep the paper preset's values and sources.
# Every field is required; `distill_pipeline run --task drinking --preset tiny` reads this file.
task: drinking            # feeding | drinking | bed_bathing | arm_manipulation
preset: tiny                   # the name the run records
seed: 1                  # master seed: ppo.seed = seed, ddpm.seed = seed + 1 (--seed replaces it)

env:
  terminate_on_success: true  # end episodes on success: the paper's modification (Table 1 note)

ppo:                     # ppo::Config (src/ppo/include/ppo/config.hpp); seed and env derive from above
  total_timesteps: 1600        # two updates
  num_envs: 4                  # 4 x 200 = 800 steps per update
  num_steps: 200              # one 200-step episode (Assistive Gym time limit) per sub-env per update
  num_threads: 2              # threads stepping the sub-envs (results do not depend on it)
  learning_rate: 0.0003       # CleanRL and SB3 default
  anneal_lr: true             # CleanRL default
  num_minibatches: 4           # minibatch 200
  update_epochs: 2             # smoke test
  adam_epsilon: 1.0e-05       # CleanRL default
  max_grad_norm: 0.5          # CleanRL default
  target_kl: null             # no early stop (CleanRL default)
  gamma: 0.99                 # CleanRL default, Assistive Gym
  gae_lambda: 0.95            # CleanRL default, Assistive Gym
  clip_coef: 0.2              # CleanRL default
  clip_vloss: true            # CleanRL default
  ent_coef: 0.0               # CleanRL default, Assistive Gym
  vf_coef: 0.5                # CleanRL default
  norm_adv: true              # CleanRL default
  bootstrap_truncation: true  # bootstrap V(s') at the time limit (SB3 >= 1.4)
  actor_hidden: [100, 100]    # Assistive Gym fcnet_hiddens
  critic_hidden: [100, 100]   # Assistive Gym fcnet_hiddens
  activation: relu            # the paper: fully connected ReLU networks
  log_std_init: 0.0           # CleanRL default
  normalize_observation: true # CleanRL default
  normalize_reward: true      # CleanRL default
  observation_clip: 10.0      # CleanRL default
  reward_clip: 10.0           # CleanRL default

collect:                 # stochastic roll-outs of the trained PPO policy
  target_successes: 4          # smoke test
  mode: stochastic            # PPO's sampled actions (the paper); deterministic: the mean action
  max_episodes: 8              # smoke test
  keep_training_successes: true  # also keep successes PPO met while training (paper, Discussion)
  first_seed: 2000000         # roll-out seeds first_seed, first_seed + 1, ... (disjoint from eval)
  threads: 2                  # roll-out threads (results do not depend on it)

filter:                  # the successful subset D_succ
  max_trajectories: 4          # smoke test
  min_trajectories: 2          # smoke test
  fill_with_best_returns: true # an untrained PPO rarely succeeds: fill with the best failures

bc:                      # MLP behaviour-cloning baseline (ddpm_policy/mlp_bc.hpp); delete the section to skip it
  hidden: [32, 32]            # smoke test
  learning_rate: 0.0001       # robomimic BC (Adam)
  weight_decay: 0.0           # robomimic BC
  batch_size: 32              # smoke test
  epochs: 2                   # smoke test

ddpm:                    # ddpm_policy::Config (src/ddpm_policy/include/ddpm_policy/config.hpp)
  obs_steps: 2                 # To
  horizon: 8                   # Tp, small
  action_steps: 4              # Ta, small
  n_layer: 1                   # smoke test
  n_head: 2                    # smoke test
  n_emb: 32                    # smoke test
  p_drop_emb: 0.0             # Diffusion Policy low-dim configs
  p_drop_attn: 0.3            # Diffusion Policy default workspace
  train_timesteps: 20          # smoke test
  beta_schedule: squaredcos_cap_v2  # Diffusion Policy configs
  beta_start: 0.0001          # linear schedule only (Diffusion Policy configs)
  beta_end: 0.02              # linear schedule only (Diffusion Policy configs)
  clip_sample: true           # Diffusion Policy configs
  sampler: ddim                # DDIM: fewer passes
  inference_steps: 4           # smoke test
  learning_rate: 0.0001       # AdamW (Diffusion Policy configs)
  adam_beta1: 0.9             # Diffusion Policy transformer configs
  adam_beta2: 0.95            # Diffusion Policy transformer configs
  adam_eps: 1.0e-08           # PyTorch AdamW default
  weight_decay: 0.001         # Diffusion Policy default workspace
  warmup_steps: 10             # smoke test
  batch_size: 32               # smoke test
  epochs: 2                    # smoke test
  ema_power: 0.75             # Diffusion Policy EMAModel
  ema_inv_gamma: 1.0          # Diffusion Policy EMAModel
  ema_min_decay: 0.0          # Diffusion Policy EMAModel
  ema_max_decay: 0.9999       # Diffusion Policy EMAModel
  ema_update_after_step: 0    # Diffusion Policy EMAModel
  log_every_steps: 10          # smoke test
  checkpoint_every_epochs: 1   # resume granularity

eval:                    # paired evaluation: every policy on the same seeds
  episodes: 6                  # smoke test
  first_seed: 1000000         # seeds first_seed .. first_seed + episodes - 1, disjoint from training
  threads: 2                  # evaluation threads (results do not depend on them)
  bootstrap_resamples: 200     # smoke test
