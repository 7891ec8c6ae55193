# The whole benchmark: every registered task x every applicable method, 5 seeds.
# Sized for about 6 hours on 2 cores (lqbench run configs/full.yaml --jobs 2). Measured with
# --jobs 2 on a shared 2-core machine, the 1475 runs' own wall-clock times of training and
# evaluation sum to 14.3 hours (about 7 hours elapsed, two runs at a time); that store predates
# the recording of CPU time, so its CPU-hours are not known (a wall-clock sum on a loaded
# machine exceeds them). The sweep resumes, so it may be produced over several sittings. Regret is measured at the stated budgets:
# PPO and A2C 100k steps, RecurrentPPO 30k (LSTM of 32), SAC, TD3 and DDPG 10k (about 2.7k,
# 5k, 370, 170, 300 and 370 steps/s on one core).
name: full
envs:
  - id: lqbench/DoubleIntegrator-v1
  - id: lqbench/DoubleIntegrator-Finite-v1
  - id: lqbench/DoubleIntegrator-Sat-v1
  - id: lqbench/DoubleIntegrator-PO-v1
  - id: lqbench/GraphLaplacian-v0
  - id: lqbench/GraphLaplacian-Finite-v0
  - id: lqbench/GraphLaplacian-Sat-v0
  - id: lqbench/GraphLaplacian-PO-v0
  - id: lqbench/CartPole-v1
  - id: lqbench/CartPole-Finite-v1
  - id: lqbench/CartPole-Sat-v1
  - id: lqbench/CartPole-PO-v1
  - id: lqbench/MassSpringDamper-v1
  - id: lqbench/MassSpringDamper-Finite-v1
  - id: lqbench/MassSpringDamper-Sat-v1
  - id: lqbench/MassSpringDamper-PO-v1
  - id: lqbench/MassSpringDamper6-v1
  - id: lqbench/MassSpringDamper6-Finite-v1
  - id: lqbench/MassSpringDamper6-Sat-v1
  - id: lqbench/MassSpringDamper6-PO-v1
  - id: lqbench/Quadrotor-v1
  - id: lqbench/Quadrotor-Finite-v1
  - id: lqbench/Quadrotor-Sat-v1
  - id: lqbench/Quadrotor-PO-v1
  - id: lqbench/Spacecraft-v1
  - id: lqbench/Spacecraft-Finite-v1
  - id: lqbench/Spacecraft-Sat-v1
  - id: lqbench/Spacecraft-PO-v1
  - id: lqbench/ShearBuilding-v1
  - id: lqbench/ShearBuilding-Finite-v1
  - id: lqbench/ShearBuilding-Sat-v1
  - id: lqbench/ShearBuilding-PO-v1
  - id: lqbench/Random-v0
  - id: lqbench/Random-Finite-v0
  - id: lqbench/Random-Sat-v0
  - id: lqbench/Random-PO-v0
methods:
  - name: LQR
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
  - name: DiscountedLQR
    options: {gamma: 0.98}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
  - name: ContinuousLQR
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/CartPole-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/Quadrotor-v1
      - lqbench/Spacecraft-v1
      - lqbench/ShearBuilding-v1
  - name: LQG
    envs:
      - lqbench/DoubleIntegrator-PO-v1
      - lqbench/GraphLaplacian-PO-v0
      - lqbench/CartPole-PO-v1
      - lqbench/MassSpringDamper-PO-v1
      - lqbench/MassSpringDamper6-PO-v1
      - lqbench/Quadrotor-PO-v1
      - lqbench/Spacecraft-PO-v1
      - lqbench/ShearBuilding-PO-v1
      - lqbench/Random-PO-v0
  - name: LQG
    label: LQG-steady
    options: {steady_state_filter: true}
    envs:
      - lqbench/DoubleIntegrator-PO-v1
      - lqbench/GraphLaplacian-PO-v0
      - lqbench/CartPole-PO-v1
      - lqbench/MassSpringDamper-PO-v1
      - lqbench/MassSpringDamper6-PO-v1
      - lqbench/Quadrotor-PO-v1
      - lqbench/Spacecraft-PO-v1
      - lqbench/ShearBuilding-PO-v1
      - lqbench/Random-PO-v0
  - name: PolePlacementLQG
    envs:
      - lqbench/DoubleIntegrator-PO-v1
      - lqbench/GraphLaplacian-PO-v0
      - lqbench/CartPole-PO-v1
      - lqbench/MassSpringDamper-PO-v1
      - lqbench/MassSpringDamper6-PO-v1
      - lqbench/Quadrotor-PO-v1
      - lqbench/Spacecraft-PO-v1
      - lqbench/ShearBuilding-PO-v1
      - lqbench/Random-PO-v0
  - name: ZeroInput  # u = 0 on every task: what leaving the plant alone costs
  - name: PPO
    n_envs: 4
    total_timesteps: 100000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      n_steps: 512
      batch_size: 128
      gamma: 0.98
      learning_rate: lin_3e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
  - name: PPO
    label: PPO-stack4
    n_envs: 4
    total_timesteps: 100000
    frame_stack: 4
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      n_steps: 512
      batch_size: 128
      gamma: 0.98
      learning_rate: lin_3e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-PO-v1
      - lqbench/GraphLaplacian-PO-v0
      - lqbench/CartPole-PO-v1
      - lqbench/MassSpringDamper-PO-v1
      - lqbench/MassSpringDamper6-PO-v1
      - lqbench/Quadrotor-PO-v1
      - lqbench/Spacecraft-PO-v1
      - lqbench/ShearBuilding-PO-v1
      - lqbench/Random-PO-v0
  - name: RecurrentPPO
    n_envs: 4
    total_timesteps: 30000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      n_steps: 256
      batch_size: 128
      gamma: 0.98
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64], lstm_hidden_size: 32}
    envs:
      - lqbench/DoubleIntegrator-PO-v1
      - lqbench/GraphLaplacian-PO-v0
      - lqbench/CartPole-PO-v1
      - lqbench/MassSpringDamper-PO-v1
      - lqbench/MassSpringDamper6-PO-v1
      - lqbench/Quadrotor-PO-v1
      - lqbench/Spacecraft-PO-v1
      - lqbench/ShearBuilding-PO-v1
      - lqbench/Random-PO-v0
  - name: A2C
    n_envs: 4
    total_timesteps: 100000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      n_steps: 8
      gamma: 0.98
      learning_rate: lin_7e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
  - name: SAC
    total_timesteps: 10000
    normalize: {norm_obs: false, norm_reward: true}
    hyperparams:
      learning_starts: 1000
      gamma: 0.98
      learning_rate: 0.001
      ent_coef: auto_0.1
      policy_kwargs: {net_arch: [64, 64]}
  - name: TD3
    total_timesteps: 10000
    normalize: {norm_obs: false, norm_reward: true}
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      gamma: 0.98
      policy_kwargs: {net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
  - name: DDPG
    total_timesteps: 10000
    normalize: {norm_obs: false, norm_reward: true}
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      gamma: 0.98
      policy_kwargs: {net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
seeds: [0, 1, 2, 3, 4]
evaluation:
  episodes: 200
  seed: 1000000
  curve_episodes: 20
  curve_seed: 1500000
  frequency: 5000
