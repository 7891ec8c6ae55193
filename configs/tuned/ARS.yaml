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
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.020181693628140724
      delta_std: 0.1731952469165039
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.020181693628140724
      delta_std: 0.1731952469165039
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.020181693628140724
      delta_std: 0.1731952469165039
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.020181693628140724
      delta_std: 0.1731952469165039
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.020181693628140724
      delta_std: 0.1731952469165039
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 8
      n_top: 7
      learning_rate: 0.007637662950482242
      delta_std: 0.29960628118105737
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 8
      n_top: 7
      learning_rate: 0.007637662950482242
      delta_std: 0.29960628118105737
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 8
      n_top: 7
      learning_rate: 0.007637662950482242
      delta_std: 0.29960628118105737
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 8
      n_top: 7
      learning_rate: 0.007637662950482242
      delta_std: 0.29960628118105737
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 8
      n_top: 7
      learning_rate: 0.007637662950482242
      delta_std: 0.29960628118105737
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
    hyperparams:
      n_delta: 64
      n_top: 29
      learning_rate: 0.01592946749896444
      delta_std: 0.11279811841043816
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 64
      n_top: 29
      learning_rate: 0.01592946749896444
      delta_std: 0.11279811841043816
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 64
      n_top: 29
      learning_rate: 0.01592946749896444
      delta_std: 0.11279811841043816
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 64
      n_top: 29
      learning_rate: 0.01592946749896444
      delta_std: 0.11279811841043816
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 64
      n_top: 29
      learning_rate: 0.01592946749896444
      delta_std: 0.11279811841043816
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
    hyperparams:
      n_delta: 64
      n_top: 51
      learning_rate: 0.06820148537348061
      delta_std: 0.1961091416197613
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 64
      n_top: 51
      learning_rate: 0.06820148537348061
      delta_std: 0.1961091416197613
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 64
      n_top: 51
      learning_rate: 0.06820148537348061
      delta_std: 0.1961091416197613
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 64
      n_top: 51
      learning_rate: 0.06820148537348061
      delta_std: 0.1961091416197613
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 64
      n_top: 51
      learning_rate: 0.06820148537348061
      delta_std: 0.1961091416197613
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
