# The shipped demonstration policy (agents/policies/rockwall_maskableppo/):
#   python train.py --config configs/rockwall_maskableppo.yaml
# torque_scale 1.0: at the rock wall's default (0.7) fewer walls allow any transition
# (greedy: 2 of 20 walls vs 7 of 20 at 1.0); see docs/benchmark.md.
env_id: brlv_gym/RockWall-v0
env_kwargs: {torque_scale: 1.0}
algo: MaskablePPO
total_timesteps: 1024
seed: 0
n_envs: 2
n_steps: 128
batch_size: 64
n_epochs: 10
learning_rate: 0.001
ent_coef: 0.01
net_arch: [64, 64]
eval_freq: 512
eval_episodes: 4
checkpoint_freq: 256
export: agents/policies/rockwall_maskableppo
