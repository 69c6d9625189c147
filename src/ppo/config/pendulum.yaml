# Pendulum-v1 with the settings of RLtools' Pendulum PPO example (shared/anchors/README.md):
# 4 envs x 1024 steps, 75 updates, 64-64 ReLU, minibatch 256, 2 epochs, Adam lr 1e-3,
# gamma 0.9, lambda 0.95, clip 0.2. Everything not listed keeps the CleanRL default.
env: pendulum
seed: 1
total_timesteps: 307200
num_envs: 4
num_steps: 1024
num_minibatches: 16
update_epochs: 2
learning_rate: 1.0e-3
gamma: 0.9
gae_lambda: 0.95
clip_coef: 0.2
actor_hidden: [64, 64]
critic_hidden: [64, 64]
activation: relu
