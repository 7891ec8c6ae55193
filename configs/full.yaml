# The whole benchmark: every registered task x every applicable method, 5 seeds for every
# learned method (a model-based one runs once per task: its numbers do not depend on the seed),
# under the training protocol (state-bound termination at 10 sigma, reward normalisation, each
# task's default discount: lqbench list-envs). Every RL learner gets the same budget on a
# task, on- and off-policy alike: 100k environment steps, 1M on every CartPole and Quadrotor
# task, where the learning curves still fall at 100k (the overrides of PPO below);
# IdentifiedLQR 10k (its curve covers 10^2 ... 10^4 steps).
#
# CPU cost, estimated from single-run throughput on one core of this machine (PPO and A2C about
# 2.7k steps/s, ARS faster, RecurrentPPO (LSTM 32) about 1k, SAC, TD3 and DDPG about 370 with
# 64x64 networks, so about 5 minutes a 100k-step run and 45 a 1M-step one): on the linear
# tasks the 450 off-policy runs dominate, about 104 CPU-hours (the 100 on CartPole and
# Quadrotor, at 1M, take 75 of them); everything else (818 runs) adds about 20.
#
# The linearised MuJoCo tasks (cart-pole, inverted pendulum, double inverted pendulum: nominal
# at initial spreads 0.25, 1 and 2, -Wide, -Finite, -Sat for the cart-pole, -PO; the humanoid
# balancing on one leg) add 701 runs, most of their cost the 270 off-policy runs: about 29
# CPU-hours more (the MuJoCo step runs at about half the linear env's rate, still far above
# what a learner consumes).
#
# The constrained tasks (-Det for the nine linear plants: the -Sat task without noise; -Box
# for CartPole, Quadrotor and ShearBuilding: state limits) with every learner that runs on
# -Sat, and the constrained baselines (SaturatedLQR, GainScheduledLQR, MPC with horizon 30,
# ConstrainedLQR on -Det but Spacecraft's and ShearBuilding's, ExplicitMPC on the double
# integrator) on every constrained task, add 488 runs: the 180 off-policy ones about 55
# CPU-hours (the 60 on CartPole's and Quadrotor's -Det and -Box, at 1M, 45 of them), the rest
# about 10 (MPC at about 1-10 ms a step, ConstrainedLQR up to about 50 ms). About 220
# CPU-hours in all, 2457 runs (2200 learned, 257 model-based), of which the 160 off-policy
# runs at 1M take 120. The sweep resumes where it stopped (lqbench run configs/full.yaml
# --jobs 2), so it may be produced over several sittings.
#
# Tuning (lqbench tune configs/full.yaml): every learned method, 10 trials of 2 seeds x 20k
# steps (IdentifiedLQR 10k, its run budget) on the nominal task of each of the 13 plant
# families. Measured (CPU-hours for the 13 or 12 studies): IdentifiedLQR 0.59, PPO 1.2,
# RecurrentPPO 4.1, A2C 0.43, ARS 0.40; an off-policy trial takes 2-7 CPU-minutes, so
# SAC, TD3 and DDPG need about 8 each: about 30 CPU-hours in all. A learning rate given as
# lin_x here is tuned as the start of that linear decay (PPO, PPO-stack4 and A2C), ARS's
# step size around its default 0.02. Each study ends with its confirmation (tuning.confirm
# below): its best trial and the config's own values trained for the run budget, about as
# much again as its trials, more on the two 1M-step families (measured, CPU-hours for the 13
# confirmations: IdentifiedLQR 0.04, whose trials already train for its run budget; A2C
# 0.84 and ARS 0.70, of which CartPole's and Quadrotor's 0.44 and 0.41; PPO 3.2, of which
# 1.3 and 1.0 for CartPole and Quadrotor, where its best trials' short rollouts and many
# epochs are slow, and about 6 CPU-minutes a 100k-step study; for
# SAC, TD3 and DDPG about 6 CPU-hours each on those two families, 4 candidate runs of about
# 45 minutes on each; RecurrentPPO and PPO-stack4, tuned there for their 1M-step -PO runs,
# about 2.2 and 1.3). A learner's method names its tuned file once all its studies are
# done and confirmed (so far IdentifiedLQR, PPO, A2C and ARS); until every learner has one,
# lqbench run configs/full.yaml runs the tuned ones and leaves the others out (a run of an
# untuned learner is refused).
name: full
envs:
  - id: lqbench/DoubleIntegrator-v1
  - id: lqbench/DoubleIntegrator-Finite-v1
  - id: lqbench/DoubleIntegrator-Sat-v1
  - id: lqbench/DoubleIntegrator-PO-v1
  - id: lqbench/DoubleIntegrator-Det-v1
  - id: lqbench/GraphLaplacian-v0
  - id: lqbench/GraphLaplacian-Finite-v0
  - id: lqbench/GraphLaplacian-Sat-v0
  - id: lqbench/GraphLaplacian-PO-v0
  - id: lqbench/GraphLaplacian-Det-v0
  - id: lqbench/CartPole-v1
  - id: lqbench/CartPole-Finite-v1
  - id: lqbench/CartPole-Sat-v1
  - id: lqbench/CartPole-PO-v1
  - id: lqbench/CartPole-Det-v1
  - id: lqbench/CartPole-Box-v1
  - id: lqbench/MassSpringDamper-v1
  - id: lqbench/MassSpringDamper-Finite-v1
  - id: lqbench/MassSpringDamper-Sat-v1
  - id: lqbench/MassSpringDamper-PO-v1
  - id: lqbench/MassSpringDamper-Det-v1
  - id: lqbench/MassSpringDamper6-v1
  - id: lqbench/MassSpringDamper6-Finite-v1
  - id: lqbench/MassSpringDamper6-Sat-v1
  - id: lqbench/MassSpringDamper6-PO-v1
  - id: lqbench/MassSpringDamper6-Det-v1
  - id: lqbench/Quadrotor-v1
  - id: lqbench/Quadrotor-Finite-v1
  - id: lqbench/Quadrotor-Sat-v1
  - id: lqbench/Quadrotor-PO-v1
  - id: lqbench/Quadrotor-Det-v1
  - id: lqbench/Quadrotor-Box-v1
  - id: lqbench/Spacecraft-v1
  - id: lqbench/Spacecraft-Finite-v1
  - id: lqbench/Spacecraft-Sat-v1
  - id: lqbench/Spacecraft-PO-v1
  - id: lqbench/Spacecraft-Det-v1
  - id: lqbench/ShearBuilding-v1
  - id: lqbench/ShearBuilding-Finite-v1
  - id: lqbench/ShearBuilding-Sat-v1
  - id: lqbench/ShearBuilding-PO-v1
  - id: lqbench/ShearBuilding-Det-v1
  - id: lqbench/ShearBuilding-Box-v1
  - id: lqbench/Random-v0
  - id: lqbench/Random-Finite-v0
  - id: lqbench/Random-Sat-v0
  - id: lqbench/Random-PO-v0
  - id: lqbench/Random-Det-v0
  - id: lqbench/MuJoCoCartPole-v0
  - id: lqbench/MuJoCoCartPole-v0
    kwargs: {spread: 0.25}
  - id: lqbench/MuJoCoCartPole-v0
    kwargs: {spread: 2}
  - id: lqbench/MuJoCoCartPole-Finite-v0
  - id: lqbench/MuJoCoCartPole-Sat-v0
  - id: lqbench/MuJoCoCartPole-Wide-v0
  - id: lqbench/MuJoCoCartPole-PO-v0
  - id: lqbench/MuJoCoInvertedPendulum-v0
  - id: lqbench/MuJoCoInvertedPendulum-v0
    kwargs: {spread: 0.25}
  - id: lqbench/MuJoCoInvertedPendulum-v0
    kwargs: {spread: 2}
  - id: lqbench/MuJoCoInvertedPendulum-Finite-v0
  - id: lqbench/MuJoCoInvertedPendulum-Wide-v0
  - id: lqbench/MuJoCoInvertedPendulum-PO-v0
  - id: lqbench/MuJoCoInvertedDoublePendulum-v0
  - id: lqbench/MuJoCoInvertedDoublePendulum-v0
    kwargs: {spread: 0.25}
  - id: lqbench/MuJoCoInvertedDoublePendulum-v0
    kwargs: {spread: 2}
  - id: lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
  - id: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
  - id: lqbench/MuJoCoInvertedDoublePendulum-PO-v0
  - id: lqbench/MuJoCoHumanoid-v1
methods:
  - name: LQR
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
  - name: ContinuousLQR
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/CartPole-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/Quadrotor-v1
      - lqbench/Spacecraft-v1
      - lqbench/ShearBuilding-v1
  # the robust and risk-sensitive laws against each task's noise (defaults: gamma = 2 gamma*,
  # theta = theta*/2): their exact regret is the nominal price of robustness
  - name: HInfinityLQR
    envs: &nominal
      - lqbench/DoubleIntegrator-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/CartPole-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/Quadrotor-v1
      - lqbench/Spacecraft-v1
      - lqbench/ShearBuilding-v1
      - lqbench/Random-v0
  - name: LEQG
    envs: *nominal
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
      - lqbench/MuJoCoCartPole-PO-v0
      - lqbench/MuJoCoInvertedPendulum-PO-v0
      - lqbench/MuJoCoInvertedDoublePendulum-PO-v0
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
      - lqbench/MuJoCoCartPole-PO-v0
      - lqbench/MuJoCoInvertedPendulum-PO-v0
      - lqbench/MuJoCoInvertedDoublePendulum-PO-v0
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
      - lqbench/MuJoCoCartPole-PO-v0
      - lqbench/MuJoCoInvertedPendulum-PO-v0
      - lqbench/MuJoCoInvertedDoublePendulum-PO-v0
  # the constrained baselines on every constrained task (input box; -Det: no noise; -Box:
  # state limits); the best of them is the reference there. LQR on these tasks is the
  # clipped LQR.
  - name: SaturatedLQR
    envs: &constrained
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
  - name: GainScheduledLQR
    envs: *constrained
  - name: MPC
    options: {horizon: 30}
    envs: *constrained
  # the certified constrained optimum on the noise-free tasks; not on Spacecraft-Det and
  # ShearBuilding-Det, whose states need the 256-step QP at every step until they enter
  # O_inf (Spacecraft about 2.4 s a step, 98% of its episodes start outside O_inf, some
  # 40 CPU-hours for 200 episodes of 300 steps; ShearBuilding's lightly damped storeys: 71%
  # of its episodes start outside, where even 256 steps do not certify, at 2-5 s a step):
  # their reference is the best of the other baselines
  - name: ConstrainedLQR
    envs:
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-Det-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Random-Det-v0
  - name: ExplicitMPC  # the MPC(5) law solved offline into regions, on the 2-state plant
    options: {horizon: 5, outside: qp}
    envs:
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
  - name: ZeroInput  # u = 0 on every task: what leaving the plant alone costs
  - name: IdentifiedLQR  # least squares from observations, actions and rewards, then LQR
    total_timesteps: 10000
    tuned: tuned/IdentifiedLQR.yaml
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
  - name: PPO
    n_envs: 4
    total_timesteps: 100000
    tuned: tuned/PPO.yaml
    hyperparams:
      n_steps: 512
      batch_size: 128
      learning_rate: lin_3e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
    # CartPole's and Quadrotor's learning curves still fall at 100k steps (ARS by 2-10x from
    # 56k to 100k, A2C from lost to 63-7,800x on CartPole; A2C's Quadrotor curve is lost
    # at 100k and at 19-80 % from 316k to 1M): every RL learner trains 1M steps on every task
    # of these two plants (the variants are the same plant, as hard or harder to learn)
    overrides: &converged
      lqbench/CartPole-v1: {total_timesteps: 1000000}
      lqbench/CartPole-Finite-v1: {total_timesteps: 1000000}
      lqbench/CartPole-Sat-v1: {total_timesteps: 1000000}
      lqbench/CartPole-PO-v1: {total_timesteps: 1000000}
      lqbench/CartPole-Det-v1: {total_timesteps: 1000000}
      lqbench/CartPole-Box-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-Finite-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-Sat-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-PO-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-Det-v1: {total_timesteps: 1000000}
      lqbench/Quadrotor-Box-v1: {total_timesteps: 1000000}
  - name: PPO
    label: PPO-stack4
    n_envs: 4
    total_timesteps: 100000
    frame_stack: 4
    overrides: *converged
    hyperparams:
      n_steps: 512
      batch_size: 128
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
      - lqbench/MuJoCoCartPole-PO-v0
      - lqbench/MuJoCoInvertedPendulum-PO-v0
      - lqbench/MuJoCoInvertedDoublePendulum-PO-v0
  - name: RecurrentPPO
    n_envs: 4
    total_timesteps: 100000
    overrides: *converged
    hyperparams:
      n_steps: 256
      batch_size: 128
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
      - lqbench/MuJoCoCartPole-PO-v0
      - lqbench/MuJoCoInvertedPendulum-PO-v0
      - lqbench/MuJoCoInvertedDoublePendulum-PO-v0
  - name: A2C
    n_envs: 4
    total_timesteps: 100000
    overrides: *converged
    tuned: tuned/A2C.yaml
    hyperparams:
      n_steps: 8
      learning_rate: lin_7e-4
      policy_kwargs: {log_std_init: -1.0, net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
  - name: ARS  # linear policy (Mania, Guy and Recht 2018), sb3-contrib's defaults
    total_timesteps: 100000
    overrides: *converged
    tuned: tuned/ARS.yaml
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
  - name: SAC
    total_timesteps: 100000
    overrides: *converged
    hyperparams:
      learning_starts: 1000
      learning_rate: 0.001
      ent_coef: auto_0.1
      policy_kwargs: {net_arch: [64, 64]}
  - name: TD3
    total_timesteps: 100000
    overrides: *converged
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      policy_kwargs: {net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
  - name: DDPG
    total_timesteps: 100000
    overrides: *converged
    action_noise: {kind: normal, sigma: 0.1}
    hyperparams:
      learning_starts: 1000
      policy_kwargs: {net_arch: [64, 64]}
    envs:
      - lqbench/DoubleIntegrator-v1
      - lqbench/DoubleIntegrator-Finite-v1
      - lqbench/DoubleIntegrator-Sat-v1
      - lqbench/DoubleIntegrator-Det-v1
      - lqbench/GraphLaplacian-v0
      - lqbench/GraphLaplacian-Finite-v0
      - lqbench/GraphLaplacian-Sat-v0
      - lqbench/GraphLaplacian-Det-v0
      - lqbench/CartPole-v1
      - lqbench/CartPole-Finite-v1
      - lqbench/CartPole-Sat-v1
      - lqbench/CartPole-Det-v1
      - lqbench/CartPole-Box-v1
      - lqbench/MassSpringDamper-v1
      - lqbench/MassSpringDamper-Finite-v1
      - lqbench/MassSpringDamper-Sat-v1
      - lqbench/MassSpringDamper-Det-v1
      - lqbench/MassSpringDamper6-v1
      - lqbench/MassSpringDamper6-Finite-v1
      - lqbench/MassSpringDamper6-Sat-v1
      - lqbench/MassSpringDamper6-Det-v1
      - lqbench/Quadrotor-v1
      - lqbench/Quadrotor-Finite-v1
      - lqbench/Quadrotor-Sat-v1
      - lqbench/Quadrotor-Det-v1
      - lqbench/Quadrotor-Box-v1
      - lqbench/Spacecraft-v1
      - lqbench/Spacecraft-Finite-v1
      - lqbench/Spacecraft-Sat-v1
      - lqbench/Spacecraft-Det-v1
      - lqbench/ShearBuilding-v1
      - lqbench/ShearBuilding-Finite-v1
      - lqbench/ShearBuilding-Sat-v1
      - lqbench/ShearBuilding-Det-v1
      - lqbench/ShearBuilding-Box-v1
      - lqbench/Random-v0
      - lqbench/Random-Finite-v0
      - lqbench/Random-Sat-v0
      - lqbench/Random-Det-v0
      - lqbench/MuJoCoCartPole-v0
      - lqbench/MuJoCoCartPole-Finite-v0
      - lqbench/MuJoCoCartPole-Sat-v0
      - lqbench/MuJoCoCartPole-Wide-v0
      - lqbench/MuJoCoInvertedPendulum-v0
      - lqbench/MuJoCoInvertedPendulum-Finite-v0
      - lqbench/MuJoCoInvertedPendulum-Wide-v0
      - lqbench/MuJoCoInvertedDoublePendulum-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Finite-v0
      - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
      - lqbench/MuJoCoHumanoid-v1
seeds: [0, 1, 2, 3, 4]
evaluation:
  episodes: 200
  seed: 1000000
  curve_episodes: 20
  curve_seed: 1500000
tuning:
  trials: 10
  steps: 20000
  seeds: [100, 101]
  # the best trial and the config's own values trained again for the run budget (100k) on
  # the same seeds; the better there gives the family's values (PPO's best DoubleIntegrator
  # trial at 20k steps, 33 %, left 3 of 5 100k-step runs losing episodes, where the
  # config's own values reach 1.6-2.2 %)
  confirm: 1
  envs:
    - lqbench/DoubleIntegrator-v1
    - lqbench/GraphLaplacian-v0
    - lqbench/CartPole-v1
    - lqbench/MassSpringDamper-v1
    - lqbench/MassSpringDamper6-v1
    - lqbench/Quadrotor-v1
    - lqbench/Spacecraft-v1
    - lqbench/ShearBuilding-v1
    - lqbench/Random-v0
    # the MuJoCo families on their -Wide task (the nominal id is in envs at three spreads)
    - lqbench/MuJoCoCartPole-Wide-v0
    - lqbench/MuJoCoInvertedPendulum-Wide-v0
    - lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    - lqbench/MuJoCoHumanoid-v1
# online regret over one long episode per seed on the graph-Laplacian system (Dean et al.'s
# example), its model hidden from the learners: certainty equivalence, Thompson sampling,
# optimism (OFU, at its theoretical radius and at 1% of it) and robust adaptive SLS learn
# [A B] from the task's prior (the stabilising gain 0.1 I and a nominal model from 100
# rollouts of 6 steps with bootstrap bounds), beside the fixed robust design from that prior
# and the fixed H-infinity and risk-sensitive gains designed on the true model; 10^5 steps,
# 20 seeds (about 30 CPU-minutes, most of it the robust re-designs)
online:
  envs: [lqbench/GraphLaplacian-v0]
  prior: {initial_gain: [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]], rollouts: 100}
  methods:
    - name: CertaintyEquivalentLQR
    - name: ThompsonSamplingLQR
    - name: OptimisticLQR
    - name: OptimisticLQR
      label: OptimisticLQR-r0.01
      options: {radius_scale: 0.01}
    - name: RobustAdaptiveLQR
    - name: RobustLQR
    - name: HInfinityLQR
    - name: LEQG
  horizon: 100000
  seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
# robustness to model error: the nominal designs on perturbed plants A + dA (|dA| = 1%, 3%,
# 10% of |A|, 100 random directions each; exact costs, seconds)
robustness:
  envs: *nominal
  methods:
    - {name: LQR}
    - {name: HInfinityLQR}
    - {name: LEQG}
    # SLS certified for |dA| <= 3% |A| (FIR 8 steps), on the plants where such a design exists
    - {name: RobustLQR, options: {eps_A: 0.03, relative: true}, envs: [lqbench/DoubleIntegrator-v1, lqbench/GraphLaplacian-v0]}
  sizes: [0.01, 0.03, 0.1]
  draws: 100
