# PointReach: a 2-D point to a random goal; learns in a few seconds (the package's learning test).
env: point_reach
seed: 1
total_timesteps: 20480
num_envs: 8
num_steps: 256
num_minibatches: 8
update_epochs: 4
learning_rate: 3.0e-3
gamma: 0.95
