# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: IdentifiedLQR
method: IdentifiedLQR
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/IdentifiedLQR/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 1
    best_value: -9.0
    cpu_seconds: 42.229
    wall_seconds: 41.41
    confirmed: trial 1
    confirmation:
      config: -3.3437352297823977
      trial 1: -9.0
    confirm_cpu_seconds: 1.488
    confirm_wall_seconds: 2.327
  lqbench/GraphLaplacian-v0:
    study: full/IdentifiedLQR/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 0
    best_value: -9.0
    cpu_seconds: 51.392
    wall_seconds: 50.169
    confirmed: trial 0
    confirmation:
      config: -2.3543148822344557
      trial 0: -9.0
    confirm_cpu_seconds: 2.884
    confirm_wall_seconds: 4.49
  lqbench/CartPole-v1:
    study: full/IdentifiedLQR/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 0
    best_value: -9.0
    cpu_seconds: 58.126
    wall_seconds: 56.733
    confirmed: config
    confirmation:
      config: -9.0
      trial 0: -9.0
    confirm_cpu_seconds: 2.425
    confirm_wall_seconds: 3.657
  lqbench/MassSpringDamper-v1:
    study: full/IdentifiedLQR/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 5
    best_value: -9.0
    cpu_seconds: 50.931
    wall_seconds: 51.21
    confirmed: config
    confirmation:
      config: -9.0
      trial 5: -9.0
    confirm_cpu_seconds: 2.233
    confirm_wall_seconds: 3.42
  lqbench/MassSpringDamper6-v1:
    study: full/IdentifiedLQR/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 1
    best_value: -6.064928008638036
    cpu_seconds: 180.239
    wall_seconds: 180.224
    confirmed: trial 1
    confirmation:
      config: -5.022981767249606
      trial 1: -6.064928008638036
    confirm_cpu_seconds: 6.827
    confirm_wall_seconds: 10.546
  lqbench/Quadrotor-v1:
    study: full/IdentifiedLQR/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 1
    best_value: -9.0
    cpu_seconds: 428.914
    wall_seconds: 430.872
    confirmed: trial 1
    confirmation:
      config: -2.657190185926769
      trial 1: -9.0
    confirm_cpu_seconds: 31.073
    confirm_wall_seconds: 58.277
  lqbench/Spacecraft-v1:
    study: full/IdentifiedLQR/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 9
    best_value: -4.438177727608435
    cpu_seconds: 114.343
    wall_seconds: 112.706
    confirmed: trial 9
    confirmation:
      config: -4.102219464374436
      trial 9: -4.438177727608435
    confirm_cpu_seconds: 16.743
    confirm_wall_seconds: 34.09
  lqbench/ShearBuilding-v1:
    study: full/IdentifiedLQR/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 2
    best_value: -9.0
    cpu_seconds: 81.704
    wall_seconds: 82.207
    confirmed: trial 2
    confirmation:
      config: -2.0186261250287654
      trial 2: -9.0
    confirm_cpu_seconds: 7.873
    confirm_wall_seconds: 16.183
  lqbench/Random-v0:
    study: full/IdentifiedLQR/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 6
    best_value: -9.0
    cpu_seconds: 65.355
    wall_seconds: 63.315
    confirmed: config
    confirmation:
      config: -9.0
      trial 6: -9.0
    confirm_cpu_seconds: 6.214
    confirm_wall_seconds: 12.633
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/IdentifiedLQR/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 7
    best_value: -2.254044930695382
    cpu_seconds: 120.226
    wall_seconds: 120.091
    confirmed: config
    confirmation:
      config: -2.3238109479979587
      trial 7: -2.254044930695382
    confirm_cpu_seconds: 8.547
    confirm_wall_seconds: 17.396
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/IdentifiedLQR/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 0
    best_value: -9.0
    cpu_seconds: 110.253
    wall_seconds: 111.293
    confirmed: trial 0
    confirmation:
      config: -4.0097838042584435
      trial 0: -9.0
    confirm_cpu_seconds: 8.027
    confirm_wall_seconds: 16.326
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/IdentifiedLQR/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 1
    best_value: -9.0
    cpu_seconds: 96.119
    wall_seconds: 96.958
    confirmed: trial 1
    confirmation:
      config: 3.665832405973213
      trial 1: -9.0
    confirm_cpu_seconds: 13.698
    confirm_wall_seconds: 27.887
  lqbench/MuJoCoHumanoid-v1:
    study: full/IdentifiedLQR/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 5
    best_value: -0.10505000604205639
    cpu_seconds: 733.989
    wall_seconds: 703.003
    confirmed: trial 5
    confirmation:
      config: 6.708631962701627
      trial 5: -0.10505000604205639
    confirm_cpu_seconds: 19.231
    confirm_wall_seconds: 39.197
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      exploration: 1.649591470994991
      episode_length: 50
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      exploration: 1.649591470994991
      episode_length: 50
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      exploration: 1.649591470994991
      episode_length: 50
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      exploration: 1.649591470994991
      episode_length: 50
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      exploration: 1.649591470994991
      episode_length: 50
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      exploration: 0.48136344358405203
      episode_length: 100
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      exploration: 0.48136344358405203
      episode_length: 100
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      exploration: 0.48136344358405203
      episode_length: 100
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      exploration: 0.48136344358405203
      episode_length: 100
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      exploration: 0.48136344358405203
      episode_length: 100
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
    hyperparams:
      exploration: 2.352466561190868
      episode_length: 50
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      exploration: 2.352466561190868
      episode_length: 50
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      exploration: 2.352466561190868
      episode_length: 50
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      exploration: 2.352466561190868
      episode_length: 50
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      exploration: 2.352466561190868
      episode_length: 50
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      exploration: 2.3395249460681495
      episode_length: 20
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      exploration: 2.97244098119644
      episode_length: 20
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      exploration: 2.97244098119644
      episode_length: 20
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      exploration: 2.97244098119644
      episode_length: 20
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      exploration: 2.97244098119644
      episode_length: 20
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      exploration: 2.97244098119644
      episode_length: 20
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      exploration: 0.49663653221659537
      episode_length: 10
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
    hyperparams: {}
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams: {}
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      exploration: 0.14584866106508795
      episode_length: 10
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      exploration: 0.14584866106508795
      episode_length: 10
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      exploration: 0.14584866106508795
      episode_length: 10
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      exploration: 0.14584866106508795
      episode_length: 10
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      exploration: 0.14687790863698474
      episode_length: 50
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      exploration: 0.14687790863698474
      episode_length: 50
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      exploration: 0.14687790863698474
      episode_length: 50
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      exploration: 0.14687790863698474
      episode_length: 50
  lqbench/MuJoCoHumanoid-v1:
    tuned_on: lqbench/MuJoCoHumanoid-v1
    hyperparams:
      exploration: 0.10753839807601163
      episode_length: 20
confirm: 1
