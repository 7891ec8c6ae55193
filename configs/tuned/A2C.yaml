# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: A2C
method: A2C
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/A2C/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 9
    best_value: -0.540555465371185
    cpu_seconds: 89.272
    wall_seconds: 141.674
    confirmed: trial 9
    confirmation:
      config: -0.35706661093970077
      trial 9: -0.5649840174541474
    confirm_cpu_seconds: 175.737
    confirm_wall_seconds: 402.72
  lqbench/GraphLaplacian-v0:
    study: full/A2C/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 2
    best_value: 0.18091572483038182
    cpu_seconds: 70.503
    wall_seconds: 76.996
    confirmed: trial 2
    confirmation:
      config: 1.5207822782149616
      trial 2: -0.9903634482743295
    confirm_cpu_seconds: 170.835
    confirm_wall_seconds: 344.07
  lqbench/CartPole-v1:
    study: full/A2C/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 8
    best_value: 12.388124610366535
    cpu_seconds: 75.093
    wall_seconds: 75.855
    confirmed: trial 8
    confirmation:
      config: -0.23530649488806926
      trial 8: -0.8197414379504625
    confirm_cpu_seconds: 726.532
    confirm_wall_seconds: 732.794
  lqbench/MassSpringDamper-v1:
    study: full/A2C/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.10569440078971858
    cpu_seconds: 74.048
    wall_seconds: 101.055
    confirmed: trial 8
    confirmation:
      config: 2.5186135900011917
      trial 8: -0.02306966751850568
    confirm_cpu_seconds: 62.347
    confirm_wall_seconds: 124.457
  lqbench/MassSpringDamper6-v1:
    study: full/A2C/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 0
    best_value: 0.053220287637763236
    cpu_seconds: 80.375
    wall_seconds: 127.279
    confirmed: trial 0
    confirmation:
      config: 1.8214624021170953
      trial 0: 0.14114632536586083
    confirm_cpu_seconds: 76.502
    confirm_wall_seconds: 117.303
  lqbench/Quadrotor-v1:
    study: full/A2C/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 4
    best_value: 5.155321735685875
    cpu_seconds: 101.349
    wall_seconds: 154.739
    confirmed: config
    confirmation:
      config: -0.46202202533065395
      trial 4: 4.9319117560795505
    confirm_cpu_seconds: 866.828
    confirm_wall_seconds: 887.994
  lqbench/Spacecraft-v1:
    study: full/A2C/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 8
    best_value: 1.0483281755788685
    cpu_seconds: 62.495
    wall_seconds: 90.772
    confirmed: trial 8
    confirmation:
      config: 1.679240550024762
      trial 8: 1.0477132073191802
    confirm_cpu_seconds: 71.16
    confirm_wall_seconds: 108.46
  lqbench/ShearBuilding-v1:
    study: full/A2C/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 9
    best_value: -0.5467495948138
    cpu_seconds: 125.04
    wall_seconds: 231.567
    confirmed: config
    confirmation:
      config: -0.5554411028421625
      trial 9: -0.5468734615046296
    confirm_cpu_seconds: 93.516
    confirm_wall_seconds: 141.637
  lqbench/Random-v0:
    study: full/A2C/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 3
    best_value: -0.5579273506185449
    cpu_seconds: 174.368
    wall_seconds: 350.046
    confirmed: trial 3
    confirmation:
      config: -1.4409304579068496
      trial 3: -1.6144837358926343
    confirm_cpu_seconds: 187.275
    confirm_wall_seconds: 282.951
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/A2C/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 4
    best_value: 2.445385323567928
    cpu_seconds: 173.471
    wall_seconds: 338.669
    confirmed: config
    confirmation:
      config: 2.428406813858552
      trial 4: 2.4541122991250486
    confirm_cpu_seconds: 182.748
    confirm_wall_seconds: 301.26
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/A2C/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 7
    best_value: 3.433886983452071
    cpu_seconds: 109.774
    wall_seconds: 216.33
    confirmed: trial 7
    confirmation:
      config: 3.5463311146153864
      trial 7: 3.4491602574486735
    confirm_cpu_seconds: 107.53
    confirm_wall_seconds: 147.668
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/A2C/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 5
    best_value: 3.6796665107770683
    cpu_seconds: 132.642
    wall_seconds: 228.975
    confirmed: config
    confirmation:
      config: 3.6644563537537693
      trial 5: 3.6772496452306767
    confirm_cpu_seconds: 110.371
    confirm_wall_seconds: 111.026
  lqbench/MuJoCoHumanoid-v1:
    study: full/A2C/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 0
    best_value: 6.70716099488952
    cpu_seconds: 262.314
    wall_seconds: 438.482
    confirmed: trial 0
    confirmation:
      config: 6.7479817170536345
      trial 0: 6.707672728172327
    confirm_cpu_seconds: 179.766
    confirm_wall_seconds: 180.507
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 1
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: lin_0.0001333764239286483
      ent_coef: 0.0075464199995020865
      max_grad_norm: 2.3600472134613777
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.866303873320649
      vf_coef: 0.1366968662075328
      normalize_advantage: true
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 1
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: lin_0.0001333764239286483
      ent_coef: 0.0075464199995020865
      max_grad_norm: 2.3600472134613777
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.866303873320649
      vf_coef: 0.1366968662075328
      normalize_advantage: true
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 1
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: lin_0.0001333764239286483
      ent_coef: 0.0075464199995020865
      max_grad_norm: 2.3600472134613777
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.866303873320649
      vf_coef: 0.1366968662075328
      normalize_advantage: true
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 1
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: lin_0.0001333764239286483
      ent_coef: 0.0075464199995020865
      max_grad_norm: 2.3600472134613777
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.866303873320649
      vf_coef: 0.1366968662075328
      normalize_advantage: true
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 1
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: lin_0.0001333764239286483
      ent_coef: 0.0075464199995020865
      max_grad_norm: 2.3600472134613777
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.866303873320649
      vf_coef: 0.1366968662075328
      normalize_advantage: true
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 2
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00022746443549406776
      ent_coef: 4.3008241198178e-05
      max_grad_norm: 2.189022418670982
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2208155178805895
      vf_coef: 0.11491992725383904
      normalize_advantage: false
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 2
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00022746443549406776
      ent_coef: 4.3008241198178e-05
      max_grad_norm: 2.189022418670982
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2208155178805895
      vf_coef: 0.11491992725383904
      normalize_advantage: false
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 2
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00022746443549406776
      ent_coef: 4.3008241198178e-05
      max_grad_norm: 2.189022418670982
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2208155178805895
      vf_coef: 0.11491992725383904
      normalize_advantage: false
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 2
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00022746443549406776
      ent_coef: 4.3008241198178e-05
      max_grad_norm: 2.189022418670982
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2208155178805895
      vf_coef: 0.11491992725383904
      normalize_advantage: false
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 2
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.00022746443549406776
      ent_coef: 4.3008241198178e-05
      max_grad_norm: 2.189022418670982
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2208155178805895
      vf_coef: 0.11491992725383904
      normalize_advantage: false
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: lin_0.001800054340635458
      ent_coef: 1.602916461259868e-05
      max_grad_norm: 1.828695326902671
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.3275854283357782
      vf_coef: 0.6092423899416762
      normalize_advantage: true
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: lin_9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: lin_0.0002809262784783342
      ent_coef: 5.467236388591723e-07
      max_grad_norm: 0.5221723895507971
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.6332607758379503
      vf_coef: 0.8200124157615364
      normalize_advantage: false
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: lin_0.0002809262784783342
      ent_coef: 5.467236388591723e-07
      max_grad_norm: 0.5221723895507971
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.6332607758379503
      vf_coef: 0.8200124157615364
      normalize_advantage: false
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: lin_0.0002809262784783342
      ent_coef: 5.467236388591723e-07
      max_grad_norm: 0.5221723895507971
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.6332607758379503
      vf_coef: 0.8200124157615364
      normalize_advantage: false
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: lin_0.0002809262784783342
      ent_coef: 5.467236388591723e-07
      max_grad_norm: 0.5221723895507971
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.6332607758379503
      vf_coef: 0.8200124157615364
      normalize_advantage: false
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: lin_0.0002809262784783342
      ent_coef: 5.467236388591723e-07
      max_grad_norm: 0.5221723895507971
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.6332607758379503
      vf_coef: 0.8200124157615364
      normalize_advantage: false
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
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: lin_1.0782262376523761e-05
      ent_coef: 3.327986686446436e-06
      max_grad_norm: 1.4887488400409417
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.1767095881576306
      vf_coef: 0.35184323066990125
      normalize_advantage: true
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: lin_1.0782262376523761e-05
      ent_coef: 3.327986686446436e-06
      max_grad_norm: 1.4887488400409417
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.1767095881576306
      vf_coef: 0.35184323066990125
      normalize_advantage: true
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: lin_1.0782262376523761e-05
      ent_coef: 3.327986686446436e-06
      max_grad_norm: 1.4887488400409417
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.1767095881576306
      vf_coef: 0.35184323066990125
      normalize_advantage: true
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: lin_1.0782262376523761e-05
      ent_coef: 3.327986686446436e-06
      max_grad_norm: 1.4887488400409417
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.1767095881576306
      vf_coef: 0.35184323066990125
      normalize_advantage: true
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: lin_1.0782262376523761e-05
      ent_coef: 3.327986686446436e-06
      max_grad_norm: 1.4887488400409417
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.1767095881576306
      vf_coef: 0.35184323066990125
      normalize_advantage: true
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
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: lin_0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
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
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: lin_0.0006646389199298261
      ent_coef: 1.9480499602961713e-07
      max_grad_norm: 2.304514346928622
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.1277472524658365
      vf_coef: 0.8406946993035549
      normalize_advantage: true
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: lin_0.0006646389199298261
      ent_coef: 1.9480499602961713e-07
      max_grad_norm: 2.304514346928622
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.1277472524658365
      vf_coef: 0.8406946993035549
      normalize_advantage: true
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: lin_0.0006646389199298261
      ent_coef: 1.9480499602961713e-07
      max_grad_norm: 2.304514346928622
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.1277472524658365
      vf_coef: 0.8406946993035549
      normalize_advantage: true
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: lin_0.0006646389199298261
      ent_coef: 1.9480499602961713e-07
      max_grad_norm: 2.304514346928622
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.1277472524658365
      vf_coef: 0.8406946993035549
      normalize_advantage: true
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
    n_envs: 8
    hyperparams:
      n_steps: 32
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: lin_8.446770806360292e-05
      ent_coef: 1.4016388492870234e-07
      max_grad_norm: 0.5994428118151055
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.9846843921614
      vf_coef: 0.6151744122761439
      normalize_advantage: false
confirm: 1
