# SBX (JAX) against SB3 (torch) at equal settings: SAC and TD3 with full.yaml's hyperparameters
# and 64x64 networks, 20k steps, 3 seeds, on two fully observed nominal tasks, each pair
# evaluated on the same paired episodes. The throughput half is benchmarks/bench_sbx.py.
# About 25 CPU-minutes on one core of this 2-core machine (measured, loaded: 30 min wall):
# lqbench run configs/sbx.yaml && lqbench report configs/sbx.yaml.
name: sbx
envs:
  - id: lqbench/DoubleIntegrator-v1
  - id: lqbench/CartPole-v1
methods:
  - name: LQR
  - name: SAC
    total_timesteps: 20000
    hyperparams: &sac
      learning_starts: 1000
      learning_rate: 0.001
      ent_coef: auto_0.1
      policy_kwargs: {net_arch: [64, 64]}
  - name: SBX-SAC
    total_timesteps: 20000
    hyperparams: *sac
  - name: TD3
    total_timesteps: 20000
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams: &td3
      learning_starts: 1000
      learning_rate: 0.001  # SB3's default; SBX's is 3e-4
      policy_kwargs: {net_arch: [64, 64]}
  - name: SBX-TD3
    total_timesteps: 20000
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams: *td3
seeds: [0, 1, 2]
evaluation:
  episodes: 200
  seed: 1000000
  curve_episodes: 20
  curve_seed: 1500000
