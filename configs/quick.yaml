name: quick
envs:
  - id: lqbench/DoubleIntegrator-v0
methods:
  - name: LQR
  - name: PPO
    n_envs: 4
    total_timesteps: 40000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      n_steps: 512
      batch_size: 128
      gamma: 0.98
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
  - name: SAC
    total_timesteps: 10000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      learning_starts: 1000
      gamma: 0.98
      learning_rate: 0.001
      ent_coef: auto_0.1
      policy_kwargs: {net_arch: [64, 64]}
seeds: [0, 1]
evaluation:
  episodes: 100
  seed: 1000000
  curve_episodes: 20
  curve_seed: 1500000
  frequency: 2500
