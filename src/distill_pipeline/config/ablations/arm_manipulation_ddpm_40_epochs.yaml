# Arm Manipulation ablation: the diffusion policy trained twice as long (40 epochs)
# The evening preset with the changes commented "ablation"; run it with --reuse from an evening run
# (docs/results.md): distill_pipeline run --config <this file> --out runs/NAME --reuse runs/evening-arm_manipulation
task: arm_manipulation            # feeding | drinking | bed_bathing | arm_manipulation
preset: ablation-ddpm-40-epochs  # the name the run records
seed: 1                  # master seed: ppo.seed = seed, ddpm.seed = seed + 1 (--seed replaces it)

env:
  terminate_on_success: true  # end episodes on success: the paper's modification (Table 1 note)

ppo:                     # ppo::Config (src/ppo/include/ppo/config.hpp); seed and env derive from above
  total_timesteps: 1000000    # the paper: Arm Manipulation PPO is trained for 1M steps
  num_envs: 16                # parallel sub-envs; 16 x 200 = 3200 steps per update
  num_steps: 200              # one 200-step episode (Assistive Gym time limit) per sub-env per update
  num_threads: 2              # threads stepping the sub-envs (results do not depend on it)
  learning_rate: 0.0003       # CleanRL and SB3 default
  anneal_lr: true             # CleanRL default
  num_minibatches: 25         # minibatch 128, as Assistive Gym's sgd_minibatch_size
  update_epochs: 10           # CleanRL default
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
  target_successes: 1000      # the paper: 1000 successful trajectories per task
  mode: stochastic            # PPO's sampled actions (the paper); deterministic: the mean action
  max_episodes: 20000         # cap on roll-outs (a 19 % policy needs about 5300)
  keep_training_successes: true  # also keep successes PPO met while training (paper, Discussion)
  first_seed: 2000000         # roll-out seeds first_seed, first_seed + 1, ... (disjoint from eval)
  threads: 2                  # roll-out threads (results do not depend on it)

filter:                  # the successful subset D_succ
  max_trajectories: 1000      # keep at most this many (collection successes first, by seed)
  min_trajectories: 300       # the paper: fewer than 300 degrades the method; fewer fails the run
  fill_with_best_returns: false  # smoke tests only: fill up to min_trajectories with the best failures

bc:                      # MLP behaviour-cloning baseline (ddpm_policy/mlp_bc.hpp); delete the section to skip it
  hidden: [1024, 1024]        # robomimic BC actor_layer_dims
  learning_rate: 0.0001       # robomimic BC (Adam)
  weight_decay: 0.0           # robomimic BC
  batch_size: 100             # robomimic BC
  epochs: 100                 # CPU budget: about 60k steps on 1000 successes of ~60 steps
  threads: 2                  # training threads (nn_core::set_num_threads); absent: 1

ddpm:                    # ddpm_policy::Config (src/ddpm_policy/include/ddpm_policy/config.hpp)
  obs_steps: 2                # To (Diffusion Policy low-dim configs)
  horizon: 16                 # Tp (Diffusion Policy low-dim configs)
  action_steps: 8             # Ta (Diffusion Policy low-dim configs)
  n_layer: 4                  # CPU-sized transformer (paper: 8): 56 ms per batch-64 step on 1 core
  n_head: 4                   # Diffusion Policy low-dim transformer
  n_emb: 128                  # CPU-sized transformer (paper: 256)
  p_drop_emb: 0.0             # Diffusion Policy low-dim configs
  p_drop_attn: 0.1            # less dropout for the shorter schedule (paper: 0.3)
  train_timesteps: 100        # K (Diffusion Policy configs)
  beta_schedule: squaredcos_cap_v2  # Diffusion Policy configs
  beta_start: 0.0001          # linear schedule only (Diffusion Policy configs)
  beta_end: 0.02              # linear schedule only (Diffusion Policy configs)
  clip_sample: true           # Diffusion Policy configs
  sampler: ddim               # DDIM: 10 denoising passes per plan (paper: DDPM 100)
  inference_steps: 10         # DDIM passes per plan, 3.5 ms per chunk
  learning_rate: 0.0003       # batch 64 and a ~20k-step schedule (paper: 1e-4 at batch 256)
  adam_beta1: 0.9             # Diffusion Policy transformer configs
  adam_beta2: 0.95            # Diffusion Policy transformer configs
  adam_eps: 1.0e-08           # PyTorch AdamW default
  weight_decay: 0.001         # Diffusion Policy default workspace
  warmup_steps: 500           # shorter schedule (paper: 1000)
  batch_size: 64              # CPU budget (paper: 256)
  epochs: 40                  # ablation: twice the evening preset's 20 (paper: ~230k steps of 256)
  ema_power: 0.75             # Diffusion Policy EMAModel
  ema_inv_gamma: 1.0          # Diffusion Policy EMAModel
  ema_min_decay: 0.0          # Diffusion Policy EMAModel
  ema_max_decay: 0.9999       # Diffusion Policy EMAModel
  ema_update_after_step: 0    # Diffusion Policy EMAModel
  log_every_steps: 100        # loss log and progress line period
  checkpoint_every_epochs: 2  # resume granularity
  threads: 2                  # training threads (nn_core::set_num_threads); absent: 1

eval:                    # paired evaluation: every policy on the same seeds
  episodes: 200               # per policy (the issue: at least 200)
  first_seed: 1000000         # seeds first_seed .. first_seed + episodes - 1, disjoint from training
  threads: 2                  # evaluation threads (results do not depend on them)
  bootstrap_resamples: 2000   # mean-return interval (Efron and Tibshirani)
