# Assistive Gym's own PPO settings (assistive_gym/learn.py on RLlib 1.3, shared/reference/
# assistive_gym.md section 5), mapped onto this PPO. Not representable here: RLlib's adaptive KL
# penalty (kl_coeff 0.2, kl_target 0.01) and its vf_clip_param 10 (a clip of the value loss
# itself); both are left out, and value clipping is off.
seed: 1                      # learn.py --seed default
total_timesteps: 1000000     # learn.py --train-timesteps default
num_envs: 8
num_steps: 2400              # 8 x 2400 = train_batch_size 19200 (96 episodes of 200 steps)
num_minibatches: 150         # sgd_minibatch_size 128
update_epochs: 50            # num_sgd_iter
learning_rate: 5.0e-5        # RLlib default lr
anneal_lr: false             # RLlib: constant lr
gamma: 0.99                  # RLlib default
gae_lambda: 0.95
clip_coef: 0.3               # RLlib clip_param default
clip_vloss: false
ent_coef: 0.0                # RLlib entropy_coeff default
vf_coef: 1.0                 # RLlib vf_loss_coeff default
max_grad_norm: 1.0e+9        # RLlib grad_clip None: no clipping
actor_hidden: [100, 100]     # fcnet_hiddens
critic_hidden: [100, 100]
activation: tanh             # RLlib default fcnet_activation
normalize_observation: false # observation_filter NoFilter
normalize_reward: false
