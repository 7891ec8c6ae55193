# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: ARS
method: ARS
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/ARS/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 8
    best_value: -2.037679301151867
    cpu_seconds: 71.178
    wall_seconds: 125.724
    confirmed: config
    confirmation:
      config: -1.8907201279824875
      trial 8: -1.0066976515439887
    confirm_cpu_seconds: 54.429
    confirm_wall_seconds: 54.694
  lqbench/GraphLaplacian-v0:
    study: full/ARS/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.9932479300598062
    cpu_seconds: 63.92
    wall_seconds: 133.275
    confirmed: config
    confirmation:
      config: -0.4695158837740706
      trial 8: 0.21036094026464244
    confirm_cpu_seconds: 60.144
    confirm_wall_seconds: 60.911
  lqbench/CartPole-v1:
    study: full/ARS/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 0
    best_value: 1.838920159598017
    cpu_seconds: 65.061
    wall_seconds: 135.476
    confirmed: trial 0
    confirmation:
      config: 0.9113690689488037
      trial 0: -0.8607292873032945
    confirm_cpu_seconds: 678.189
    confirm_wall_seconds: 888.227
  lqbench/MassSpringDamper-v1:
    study: full/ARS/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 2
    best_value: -0.8455645967029832
    cpu_seconds: 61.166
    wall_seconds: 124.74
    confirmed: config
    confirmation:
      config: -0.6766814780360286
      trial 2: -0.6658554045501335
    confirm_cpu_seconds: 56.737
    confirm_wall_seconds: 57.341
  lqbench/MassSpringDamper6-v1:
    study: full/ARS/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: -0.06600304725917715
    cpu_seconds: 60.413
    wall_seconds: 123.126
    confirmed: trial 8
    confirmation:
      config: -0.024505979195652363
      trial 8: -0.09978278588101658
    confirm_cpu_seconds: 65.516
    confirm_wall_seconds: 66.249
  lqbench/Quadrotor-v1:
    study: full/ARS/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: 1.9324499537293371
    cpu_seconds: 82.891
    wall_seconds: 165.083
    confirmed: trial 8
    confirmation:
      config: 0.42621078186052774
      trial 8: 0.001902788882282131
    confirm_cpu_seconds: 813.842
    confirm_wall_seconds: 1227.854
  lqbench/Spacecraft-v1:
    study: full/ARS/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 7
    best_value: 1.000086941188095
    cpu_seconds: 86.702
    wall_seconds: 171.379
    confirmed: trial 7
    confirmation:
      config: 1.0098635598694194
      trial 7: 0.9674499655240191
    confirm_cpu_seconds: 56.549
    confirm_wall_seconds: 56.926
  lqbench/ShearBuilding-v1:
    study: full/ARS/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 2
    best_value: -0.5478012568201696
    cpu_seconds: 72.128
    wall_seconds: 123.473
    confirmed: trial 2
    confirmation:
      config: -0.5367007310666427
      trial 2: -0.542259688376407
    confirm_cpu_seconds: 57.978
    confirm_wall_seconds: 58.197
  lqbench/Random-v0:
    study: full/ARS/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 0
    best_value: -0.5050100604981371
    cpu_seconds: 53.874
    wall_seconds: 74.914
    confirmed: config
    confirmation:
      config: -1.3860190555744643
      trial 0: -0.42392095450699113
    confirm_cpu_seconds: 57.837
    confirm_wall_seconds: 58.519
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/ARS/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 7
    best_value: 1.4975377882861742
    cpu_seconds: 138.142
    wall_seconds: 192.715
    confirmed: trial 7
    confirmation:
      config: 2.41240974479652
      trial 7: 1.1898295878421434
    confirm_cpu_seconds: 125.664
    confirm_wall_seconds: 129.739
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/ARS/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 6
    best_value: 3.473175595378132
    cpu_seconds: 117.382
    wall_seconds: 167.029
    confirmed: trial 6
    confirmation:
      config: 3.437597800639478
      trial 6: 2.586153757085611
    confirm_cpu_seconds: 110.157
    confirm_wall_seconds: 110.368
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/ARS/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 8
    best_value: 3.516476147438941
    cpu_seconds: 167.598
    wall_seconds: 238.661
    confirmed: trial 8
    confirmation:
      config: 3.672198139851841
      trial 8: 3.0674894857562545
    confirm_cpu_seconds: 125.324
    confirm_wall_seconds: 126.093
  lqbench/MuJoCoHumanoid-v1:
    study: full/ARS/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 5
    best_value: 6.695450691625733
    cpu_seconds: 386.877
    wall_seconds: 441.737
    confirmed: trial 5
    confirmation:
      config: 6.7517720124800835
      trial 5: 6.6723530325256775
    confirm_cpu_seconds: 239.736
    confirm_wall_seconds: 241.209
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
    hyperparams: {}
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams: {}
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams: {}
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams: {}
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams: {}
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 16
      n_top: 3
      learning_rate: 0.07512208518990203
      delta_std: 0.2308104853138823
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
      n_delta: 4
      n_top: 1
      learning_rate: 0.0002411844135560014
      delta_std: 0.2751169242501257
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0002411844135560014
      delta_std: 0.2751169242501257
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0002411844135560014
      delta_std: 0.2751169242501257
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0002411844135560014
      delta_std: 0.2751169242501257
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0002411844135560014
      delta_std: 0.2751169242501257
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.010397038097498295
      delta_std: 0.22403729697149133
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.07796658117504623
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.07796658117504623
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.07796658117504623
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.07796658117504623
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.07796658117504623
      delta_std: 0.04953791359483112
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.015406075060335525
      delta_std: 0.02089533136729263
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
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.078669072081969
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.078669072081969
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.078669072081969
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.078669072081969
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.078669072081969
      delta_std: 0.2992315246136072
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.005316562581769767
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.005316562581769767
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.005316562581769767
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.005316562581769767
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.06807994098584697
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.06807994098584697
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.06807994098584697
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.06807994098584697
      delta_std: 0.16975249393340464
  lqbench/MuJoCoHumanoid-v1:
    tuned_on: lqbench/MuJoCoHumanoid-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0004185135475527923
      delta_std: 0.07548670606533298
confirm: 1
