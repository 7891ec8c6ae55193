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
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 6
    best_value: 1.469611933725006
    cpu_seconds: 57.511
    wall_seconds: 58.43
  lqbench/GraphLaplacian-v0:
    study: full/ARS/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 6
    best_value: 0.6865334563167046
    cpu_seconds: 76.702
    wall_seconds: 77.709
  lqbench/CartPole-v1:
    study: full/ARS/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 6
    best_value: 15.8753358122255
    cpu_seconds: 69.073
    wall_seconds: 72.286
  lqbench/MassSpringDamper-v1:
    study: full/ARS/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 9
    best_value: -0.0784204243097976
    cpu_seconds: 63.119
    wall_seconds: 75.564
  lqbench/MassSpringDamper6-v1:
    study: full/ARS/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 2
    best_value: -0.06025167649037706
    cpu_seconds: 55.412
    wall_seconds: 82.383
  lqbench/Quadrotor-v1:
    study: full/ARS/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 6
    best_value: 3.160463899058315
    cpu_seconds: 58.906
    wall_seconds: 91.121
  lqbench/Spacecraft-v1:
    study: full/ARS/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 7
    best_value: 1.0462453081403755
    cpu_seconds: 87.561
    wall_seconds: 126.789
  lqbench/ShearBuilding-v1:
    study: full/ARS/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 2
    best_value: -0.546393124186538
    cpu_seconds: 78.662
    wall_seconds: 83.678
  lqbench/Random-v0:
    study: full/ARS/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 8
    best_value: 0.8823099702071351
    cpu_seconds: 65.883
    wall_seconds: 66.861
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/ARS/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 7
    best_value: 2.4595558587707003
    cpu_seconds: 112.511
    wall_seconds: 113.3
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/ARS/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 6
    best_value: 3.6095415566175286
    cpu_seconds: 88.921
    wall_seconds: 89.825
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/ARS/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 8
    best_value: 3.679498116515891
    cpu_seconds: 164.962
    wall_seconds: 166.662
  lqbench/MuJoCoHumanoid-v1:
    study: full/ARS/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 9
    best_value: 6.705395671287784
    cpu_seconds: 529.009
    wall_seconds: 696.635
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0004640716548538541
      delta_std: 0.2067766861365421
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0004640716548538541
      delta_std: 0.2067766861365421
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0004640716548538541
      delta_std: 0.2067766861365421
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0004640716548538541
      delta_std: 0.2067766861365421
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0004640716548538541
      delta_std: 0.2067766861365421
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0009720584918204759
      delta_std: 0.22768003936735462
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0009720584918204759
      delta_std: 0.22768003936735462
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0009720584918204759
      delta_std: 0.22768003936735462
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0009720584918204759
      delta_std: 0.22768003936735462
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0009720584918204759
      delta_std: 0.22768003936735462
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0013677943586798925
      delta_std: 0.2012643061903029
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0012600294795554817
      delta_std: 0.25599704931087613
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0012600294795554817
      delta_std: 0.25599704931087613
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0012600294795554817
      delta_std: 0.25599704931087613
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0012600294795554817
      delta_std: 0.25599704931087613
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0012600294795554817
      delta_std: 0.25599704931087613
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 16
      n_top: 7
      learning_rate: 0.0005132432373459873
      delta_std: 0.23211589623270876
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 16
      n_top: 7
      learning_rate: 0.0005132432373459873
      delta_std: 0.23211589623270876
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 16
      n_top: 7
      learning_rate: 0.0005132432373459873
      delta_std: 0.23211589623270876
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 16
      n_top: 7
      learning_rate: 0.0005132432373459873
      delta_std: 0.23211589623270876
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    hyperparams:
      n_delta: 16
      n_top: 7
      learning_rate: 0.0005132432373459873
      delta_std: 0.23211589623270876
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    hyperparams:
      n_delta: 4
      n_top: 1
      learning_rate: 0.0019279023478742938
      delta_std: 0.10323897908419626
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0016524286925806726
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0016524286925806726
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0016524286925806726
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0016524286925806726
      delta_std: 0.04953791359483112
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    hyperparams:
      n_delta: 8
      n_top: 6
      learning_rate: 0.0016524286925806726
      delta_std: 0.04953791359483112
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    hyperparams:
      n_delta: 16
      n_top: 4
      learning_rate: 0.0004764108513975828
      delta_std: 0.02089533136729263
  lqbench/Random-Det-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0010204137351270367
      delta_std: 0.013909019048704868
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0010204137351270367
      delta_std: 0.013909019048704868
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0010204137351270367
      delta_std: 0.013909019048704868
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0010204137351270367
      delta_std: 0.013909019048704868
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0010204137351270367
      delta_std: 0.013909019048704868
  lqbench/MuJoCoCartPole-Finite-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0016638364836608617
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0016638364836608617
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0016638364836608617
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0016638364836608617
      delta_std: 0.2992315246136072
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 3
      learning_rate: 0.0016638364836608617
      delta_std: 0.2992315246136072
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0002106571369649419
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0002106571369649419
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0002106571369649419
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    hyperparams:
      n_delta: 4
      n_top: 2
      learning_rate: 0.0002106571369649419
      delta_std: 0.23078724432090025
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.0014892034372845666
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.0014892034372845666
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.0014892034372845666
      delta_std: 0.16975249393340464
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    hyperparams:
      n_delta: 8
      n_top: 1
      learning_rate: 0.0014892034372845666
      delta_std: 0.16975249393340464
  lqbench/MuJoCoHumanoid-v1:
    tuned_on: lqbench/MuJoCoHumanoid-v1
    hyperparams:
      n_delta: 32
      n_top: 18
      learning_rate: 0.0011418669630639865
      delta_std: 0.21001918344676912
