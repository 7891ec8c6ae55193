# The training protocol's check on the three fully observed nominal tasks that must be
# learnable (DoubleIntegrator, CartPole, Quadrotor): every learner untuned with full.yaml's
# settings at an equal 50k-step budget, IdentifiedLQR at 10k, 200 evaluation episodes per seed.
# About 1.2 CPU-hours with both seeds (measured: 0.69 for its 45 runs without the off-policy
# learners' seed 1, each off-policy run 3 to 5 minutes on one core of this 2-core machine):
# lqbench run configs/learnable.yaml --jobs 2.
name: learnable
envs:
  - id: lqbench/DoubleIntegrator-v1
  - id: lqbench/CartPole-v1
  - id: lqbench/Quadrotor-v1
methods:
  - name: LQR
  - name: ZeroInput
  - name: IdentifiedLQR
    total_timesteps: 10000
  - name: PPO
    n_envs: 4
    total_timesteps: 50000
    hyperparams:
      n_steps: 512
      batch_size: 128
      learning_rate: lin_3e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
  - name: A2C
    n_envs: 4
    total_timesteps: 50000
    hyperparams:
      n_steps: 8
      learning_rate: lin_7e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
  - name: ARS
    total_timesteps: 50000
  - name: SAC
    total_timesteps: 50000
    hyperparams:
      learning_starts: 1000
      learning_rate: 0.001
      ent_coef: auto_0.1
      policy_kwargs: {net_arch: [64, 64]}
  - name: TD3
    total_timesteps: 50000
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      policy_kwargs: {net_arch: [64, 64]}
  - name: DDPG
    total_timesteps: 50000
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      policy_kwargs: {net_arch: [64, 64]}
seeds: [0, 1]
evaluation:
  episodes: 200
  seed: 1000000
  curve_episodes: 20
  curve_seed: 1500000
