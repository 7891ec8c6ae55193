# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: PPO
method: PPO
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/PPO/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 4
    best_value: -0.48635098721711023
    cpu_seconds: 213.956
    wall_seconds: 272.072
    confirmed: config
    confirmation:
      config: -0.9152888319493946
      trial 4: -0.20761868807310807
    confirm_cpu_seconds: 382.261
    confirm_wall_seconds: 809.936
  lqbench/GraphLaplacian-v0:
    study: full/PPO/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 7
    best_value: 1.1556476637246056
    cpu_seconds: 391.877
    wall_seconds: 442.189
    confirmed: trial 7
    confirmation:
      config: 0.6691697562450318
      trial 7: 0.21159164305563577
    confirm_cpu_seconds: 210.321
    confirm_wall_seconds: 436.557
  lqbench/CartPole-v1:
    study: full/PPO/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 1
    best_value: 0.8141319782055761
    cpu_seconds: 163.602
    wall_seconds: 165.56
    confirmed: config
    confirmation:
      config: -0.7574088380065279
      trial 1: 15.907124007734689
    confirm_cpu_seconds: 4576.684
    confirm_wall_seconds: 6350.968
  lqbench/MassSpringDamper-v1:
    study: full/PPO/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.7639539223408789
    cpu_seconds: 382.457
    wall_seconds: 433.6
    confirmed: config
    confirmation:
      config: -0.9240360870812158
      trial 8: -0.8494617129115551
    confirm_cpu_seconds: 417.485
    confirm_wall_seconds: 608.498
  lqbench/MassSpringDamper6-v1:
    study: full/PPO/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 3
    best_value: 0.04061139103655416
    cpu_seconds: 640.116
    wall_seconds: 875.834
    confirmed: config
    confirmation:
      config: 0.2506875037570137
      trial 3: 0.9970190724683262
    confirm_cpu_seconds: 227.822
    confirm_wall_seconds: 257.308
  lqbench/Quadrotor-v1:
    study: full/PPO/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 9
    best_value: 2.1607787923742903
    cpu_seconds: 243.877
    wall_seconds: 297.696
    confirmed: config
    confirmation:
      config: -0.8635727078418428
      trial 9: 4.882443953544389
    confirm_cpu_seconds: 3717.761
    confirm_wall_seconds: 5909.822
  lqbench/Spacecraft-v1:
    study: full/PPO/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 9
    best_value: 1.0475120631348036
    cpu_seconds: 212.62
    wall_seconds: 297.436
    confirmed: trial 9
    confirmation:
      config: 1.1167497739661256
      trial 9: 1.0415957358401813
    confirm_cpu_seconds: 78.782
    confirm_wall_seconds: 79.76
  lqbench/ShearBuilding-v1:
    study: full/PPO/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: -0.6479910272100523
    cpu_seconds: 321.762
    wall_seconds: 538.365
    confirmed: config
    confirmation:
      config: -0.6743614919721201
      trial 8: -0.4969712402888978
    confirm_cpu_seconds: 166.768
    confirm_wall_seconds: 168.659
  lqbench/Random-v0:
    study: full/PPO/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 0
    best_value: -0.4117636999143931
    cpu_seconds: 295.178
    wall_seconds: 566.059
    confirmed: config
    confirmation:
      config: -1.2153392775608434
      trial 0: -1.1300032255141352
    confirm_cpu_seconds: 345.713
    confirm_wall_seconds: 346.973
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/PPO/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 3
    best_value: 1.3388266897268588
    cpu_seconds: 345.095
    wall_seconds: 539.832
    confirmed: trial 3
    confirmation:
      config: 1.191086159695659
      trial 3: 1.1696857581825197
    confirm_cpu_seconds: 411.788
    confirm_wall_seconds: 415.921
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/PPO/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 8
    best_value: 0.34974347900566527
    cpu_seconds: 297.857
    wall_seconds: 437.967
    confirmed: config
    confirmation:
      config: -0.13104790653987786
      trial 8: 0.547329527140034
    confirm_cpu_seconds: 370.085
    confirm_wall_seconds: 373.214
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/PPO/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 9
    best_value: 3.6765484029833178
    cpu_seconds: 166.726
    wall_seconds: 193.07
    confirmed: config
    confirmation:
      config: 2.5489036228989272
      trial 9: 3.6718101745264913
    confirm_cpu_seconds: 179.09
    confirm_wall_seconds: 180.378
  lqbench/MuJoCoHumanoid-v1:
    study: full/PPO/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 1
    best_value: 6.676649350053155
    cpu_seconds: 616.058
    wall_seconds: 968.484
    confirmed: trial 1
    confirmation:
      config: 6.745279381059973
      trial 1: 6.62439278831159
    confirm_cpu_seconds: 425.718
    confirm_wall_seconds: 444.093
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams: {}
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams: {}
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams: {}
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams: {}
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams: {}
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: lin_7.177263521801986e-05
      ent_coef: 1.0746116780384292e-07
      max_grad_norm: 2.559025036240027
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5275011821604862
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: lin_7.177263521801986e-05
      ent_coef: 1.0746116780384292e-07
      max_grad_norm: 2.559025036240027
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5275011821604862
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: lin_7.177263521801986e-05
      ent_coef: 1.0746116780384292e-07
      max_grad_norm: 2.559025036240027
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5275011821604862
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: lin_7.177263521801986e-05
      ent_coef: 1.0746116780384292e-07
      max_grad_norm: 2.559025036240027
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5275011821604862
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: lin_7.177263521801986e-05
      ent_coef: 1.0746116780384292e-07
      max_grad_norm: 2.559025036240027
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5275011821604862
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams: {}
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams: {}
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams: {}
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams: {}
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams: {}
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams: {}
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams: {}
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams: {}
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams: {}
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams: {}
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams: {}
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams: {}
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_4.857409058623453e-05
      ent_coef: 4.833151639793557e-06
      max_grad_norm: 1.7925289511367382
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.7906528240368176
      batch_size: 256
      n_epochs: 5
      clip_range: 0.4
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_4.857409058623453e-05
      ent_coef: 4.833151639793557e-06
      max_grad_norm: 1.7925289511367382
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.7906528240368176
      batch_size: 256
      n_epochs: 5
      clip_range: 0.4
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_4.857409058623453e-05
      ent_coef: 4.833151639793557e-06
      max_grad_norm: 1.7925289511367382
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.7906528240368176
      batch_size: 256
      n_epochs: 5
      clip_range: 0.4
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_4.857409058623453e-05
      ent_coef: 4.833151639793557e-06
      max_grad_norm: 1.7925289511367382
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.7906528240368176
      batch_size: 256
      n_epochs: 5
      clip_range: 0.4
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_4.857409058623453e-05
      ent_coef: 4.833151639793557e-06
      max_grad_norm: 1.7925289511367382
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.7906528240368176
      batch_size: 256
      n_epochs: 5
      clip_range: 0.4
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams: {}
  lqbench/Random-Det-v0:
    tuned_on: lqbench/Random-v0
    hyperparams: {}
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    hyperparams: {}
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    hyperparams: {}
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    hyperparams: {}
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    hyperparams: {}
  lqbench/MuJoCoCartPole-Finite-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00013825216737271942
      ent_coef: 2.4938505969221226e-05
      max_grad_norm: 1.2416001563259242
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.2234666990729144
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00013825216737271942
      ent_coef: 2.4938505969221226e-05
      max_grad_norm: 1.2416001563259242
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.2234666990729144
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00013825216737271942
      ent_coef: 2.4938505969221226e-05
      max_grad_norm: 1.2416001563259242
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.2234666990729144
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00013825216737271942
      ent_coef: 2.4938505969221226e-05
      max_grad_norm: 1.2416001563259242
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.2234666990729144
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00013825216737271942
      ent_coef: 2.4938505969221226e-05
      max_grad_norm: 1.2416001563259242
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.2234666990729144
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoHumanoid-v1:
    tuned_on: lqbench/MuJoCoHumanoid-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: lin_0.00044124697277473995
      ent_coef: 0.0008645221462052625
      max_grad_norm: 1.6985974873413445
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.746519474560517
      batch_size: 128
      n_epochs: 20
      clip_range: 0.1
confirm: 1
