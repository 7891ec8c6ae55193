# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: RecurrentPPO
method: RecurrentPPO
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/RecurrentPPO/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 0
    best_value: -0.8403727021209367
    cpu_seconds: 1056.417
    wall_seconds: 2029.504
  lqbench/GraphLaplacian-v0:
    study: full/RecurrentPPO/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 11
    best_value: -0.6043389597820211
    cpu_seconds: 847.781
    wall_seconds: 931.611
  lqbench/CartPole-v1:
    study: full/RecurrentPPO/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: 1.6794868010722055
    cpu_seconds: 998.259
    wall_seconds: 1005.33
  lqbench/MassSpringDamper-v1:
    study: full/RecurrentPPO/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 7
    best_value: -0.6206042499993903
    cpu_seconds: 637.997
    wall_seconds: 752.276
  lqbench/MassSpringDamper6-v1:
    study: full/RecurrentPPO/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 7
    best_value: 0.01720713345001631
    cpu_seconds: 1839.942
    wall_seconds: 2500.027
  lqbench/Quadrotor-v1:
    study: full/RecurrentPPO/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 0
    best_value: 4.890081155827266
    cpu_seconds: 698.119
    wall_seconds: 817.599
  lqbench/Spacecraft-v1:
    study: full/RecurrentPPO/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 5
    best_value: 1.0472719413587641
    cpu_seconds: 1000.579
    wall_seconds: 1430.144
  lqbench/ShearBuilding-v1:
    study: full/RecurrentPPO/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 10
    best_value: -0.5473668722109046
    cpu_seconds: 736.259
    wall_seconds: 945.239
  lqbench/Random-v0:
    study: full/RecurrentPPO/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 9
    best_value: -0.3167815420761164
    cpu_seconds: 2394.681
    wall_seconds: 2623.642
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/RecurrentPPO/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: 2.345586016658279
    cpu_seconds: 1527.185
    wall_seconds: 1913.38
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/RecurrentPPO/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 4
    best_value: 3.1003570193599796
    cpu_seconds: 2636.512
    wall_seconds: 4230.089
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/RecurrentPPO/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 4
    best_value: 3.6722014289453004
    cpu_seconds: 391.565
    wall_seconds: 479.463
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.0001626011504060958
      ent_coef: 1.9981839147074496e-06
      max_grad_norm: 1.2993889763207755
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.1974780611846754
        lstm_hidden_size: 32
      batch_size: 256
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.0001626011504060958
      ent_coef: 1.9981839147074496e-06
      max_grad_norm: 1.2993889763207755
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.1974780611846754
        lstm_hidden_size: 32
      batch_size: 256
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.0001626011504060958
      ent_coef: 1.9981839147074496e-06
      max_grad_norm: 1.2993889763207755
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.1974780611846754
        lstm_hidden_size: 32
      batch_size: 256
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.0001626011504060958
      ent_coef: 1.9981839147074496e-06
      max_grad_norm: 1.2993889763207755
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.1974780611846754
        lstm_hidden_size: 32
      batch_size: 256
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.0001626011504060958
      ent_coef: 1.9981839147074496e-06
      max_grad_norm: 1.2993889763207755
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.1974780611846754
        lstm_hidden_size: 32
      batch_size: 256
      n_epochs: 10
      clip_range: 0.4
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 1.6224913705213188e-05
      ent_coef: 0.002605938225562929
      max_grad_norm: 0.7833763550751552
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.10065110685900441
        lstm_hidden_size: 128
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 1.6224913705213188e-05
      ent_coef: 0.002605938225562929
      max_grad_norm: 0.7833763550751552
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.10065110685900441
        lstm_hidden_size: 128
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 1.6224913705213188e-05
      ent_coef: 0.002605938225562929
      max_grad_norm: 0.7833763550751552
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.10065110685900441
        lstm_hidden_size: 128
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 1.6224913705213188e-05
      ent_coef: 0.002605938225562929
      max_grad_norm: 0.7833763550751552
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.10065110685900441
        lstm_hidden_size: 128
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 1.6224913705213188e-05
      ent_coef: 0.002605938225562929
      max_grad_norm: 0.7833763550751552
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.10065110685900441
        lstm_hidden_size: 128
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 4.999237986143024e-05
      ent_coef: 0.0007862898122507518
      max_grad_norm: 1.9980518049833276
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.9808214724332058
        lstm_hidden_size: 32
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0012854223340615146
      ent_coef: 0.03901324464068297
      max_grad_norm: 3.4043074295582474
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.1315368365359473
        lstm_hidden_size: 128
      batch_size: 128
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0012854223340615146
      ent_coef: 0.03901324464068297
      max_grad_norm: 3.4043074295582474
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.1315368365359473
        lstm_hidden_size: 128
      batch_size: 128
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0012854223340615146
      ent_coef: 0.03901324464068297
      max_grad_norm: 3.4043074295582474
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.1315368365359473
        lstm_hidden_size: 128
      batch_size: 128
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0012854223340615146
      ent_coef: 0.03901324464068297
      max_grad_norm: 3.4043074295582474
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.1315368365359473
        lstm_hidden_size: 128
      batch_size: 128
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0012854223340615146
      ent_coef: 0.03901324464068297
      max_grad_norm: 3.4043074295582474
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.1315368365359473
        lstm_hidden_size: 128
      batch_size: 128
      n_epochs: 5
      clip_range: 0.2
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: 4.313137874362616e-05
      ent_coef: 2.69435995458418e-05
      max_grad_norm: 3.8631124646972106
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.0699342274648824
        lstm_hidden_size: 128
      batch_size: 1024
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: 4.313137874362616e-05
      ent_coef: 2.69435995458418e-05
      max_grad_norm: 3.8631124646972106
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.0699342274648824
        lstm_hidden_size: 128
      batch_size: 1024
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: 4.313137874362616e-05
      ent_coef: 2.69435995458418e-05
      max_grad_norm: 3.8631124646972106
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.0699342274648824
        lstm_hidden_size: 128
      batch_size: 1024
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: 4.313137874362616e-05
      ent_coef: 2.69435995458418e-05
      max_grad_norm: 3.8631124646972106
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.0699342274648824
        lstm_hidden_size: 128
      batch_size: 1024
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 1.0
      learning_rate: 4.313137874362616e-05
      ent_coef: 2.69435995458418e-05
      max_grad_norm: 3.8631124646972106
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.0699342274648824
        lstm_hidden_size: 128
      batch_size: 1024
      n_epochs: 10
      clip_range: 0.3
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 2048
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 5.7361374509296617e-05
      ent_coef: 0.022802851926434733
      max_grad_norm: 2.6587183893014794
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -1.5149728833509517
        lstm_hidden_size: 32
      batch_size: 128
      n_epochs: 5
      clip_range: 0.1
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 4.0421015392449066e-05
      ent_coef: 1.7464415988211138e-06
      max_grad_norm: 1.7998454612112451
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -2.8133662042887746
        lstm_hidden_size: 128
      batch_size: 256
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 4.0421015392449066e-05
      ent_coef: 1.7464415988211138e-06
      max_grad_norm: 1.7998454612112451
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -2.8133662042887746
        lstm_hidden_size: 128
      batch_size: 256
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 4.0421015392449066e-05
      ent_coef: 1.7464415988211138e-06
      max_grad_norm: 1.7998454612112451
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -2.8133662042887746
        lstm_hidden_size: 128
      batch_size: 256
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 4.0421015392449066e-05
      ent_coef: 1.7464415988211138e-06
      max_grad_norm: 1.7998454612112451
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -2.8133662042887746
        lstm_hidden_size: 128
      batch_size: 256
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 4.0421015392449066e-05
      ent_coef: 1.7464415988211138e-06
      max_grad_norm: 1.7998454612112451
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -2.8133662042887746
        lstm_hidden_size: 128
      batch_size: 256
      n_epochs: 1
      clip_range: 0.4
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 2
    hyperparams:
      n_steps: 2048
      gamma: 0.995
      gae_lambda: 0.9
      learning_rate: 0.0007573184633266864
      ent_coef: 0.0011727102338770774
      max_grad_norm: 0.33345246189505096
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.213989677197833
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.3
  lqbench/Random-Det-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0004962824070531795
      ent_coef: 5.7322585450906025e-08
      max_grad_norm: 0.8153126636068067
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.8684282557742367
        lstm_hidden_size: 64
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0004962824070531795
      ent_coef: 5.7322585450906025e-08
      max_grad_norm: 0.8153126636068067
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.8684282557742367
        lstm_hidden_size: 64
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0004962824070531795
      ent_coef: 5.7322585450906025e-08
      max_grad_norm: 0.8153126636068067
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.8684282557742367
        lstm_hidden_size: 64
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0004962824070531795
      ent_coef: 5.7322585450906025e-08
      max_grad_norm: 0.8153126636068067
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.8684282557742367
        lstm_hidden_size: 64
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 2
    hyperparams:
      n_steps: 256
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0004962824070531795
      ent_coef: 5.7322585450906025e-08
      max_grad_norm: 0.8153126636068067
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -2.8684282557742367
        lstm_hidden_size: 64
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/MuJoCoCartPole-Finite-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 2048
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0015176437387660277
      ent_coef: 0.009806956435830308
      max_grad_norm: 0.46846421479337524
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.24619916316077195
        lstm_hidden_size: 16
      batch_size: 512
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 2048
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0015176437387660277
      ent_coef: 0.009806956435830308
      max_grad_norm: 0.46846421479337524
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.24619916316077195
        lstm_hidden_size: 16
      batch_size: 512
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 2048
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0015176437387660277
      ent_coef: 0.009806956435830308
      max_grad_norm: 0.46846421479337524
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.24619916316077195
        lstm_hidden_size: 16
      batch_size: 512
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 2048
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0015176437387660277
      ent_coef: 0.009806956435830308
      max_grad_norm: 0.46846421479337524
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.24619916316077195
        lstm_hidden_size: 16
      batch_size: 512
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 2048
      gamma: 0.999
      gae_lambda: 0.8
      learning_rate: 0.0015176437387660277
      ent_coef: 0.009806956435830308
      max_grad_norm: 0.46846421479337524
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.24619916316077195
        lstm_hidden_size: 16
      batch_size: 512
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: 9.001601821005305e-05
      ent_coef: 5.461867449182309e-08
      max_grad_norm: 0.8651439347601054
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5286568500935651
        lstm_hidden_size: 64
      batch_size: 16
      n_epochs: 20
      clip_range: 0.4
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: 9.001601821005305e-05
      ent_coef: 5.461867449182309e-08
      max_grad_norm: 0.8651439347601054
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5286568500935651
        lstm_hidden_size: 64
      batch_size: 16
      n_epochs: 20
      clip_range: 0.4
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: 9.001601821005305e-05
      ent_coef: 5.461867449182309e-08
      max_grad_norm: 0.8651439347601054
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5286568500935651
        lstm_hidden_size: 64
      batch_size: 16
      n_epochs: 20
      clip_range: 0.4
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 1.0
      learning_rate: 9.001601821005305e-05
      ent_coef: 5.461867449182309e-08
      max_grad_norm: 0.8651439347601054
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.5286568500935651
        lstm_hidden_size: 64
      batch_size: 16
      n_epochs: 20
      clip_range: 0.4
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0002748414496512515
      ent_coef: 3.872230330461246e-06
      max_grad_norm: 1.5658602753961077
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.1996370008107071
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.4
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0002748414496512515
      ent_coef: 3.872230330461246e-06
      max_grad_norm: 1.5658602753961077
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.1996370008107071
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.4
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0002748414496512515
      ent_coef: 3.872230330461246e-06
      max_grad_norm: 1.5658602753961077
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.1996370008107071
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.4
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0002748414496512515
      ent_coef: 3.872230330461246e-06
      max_grad_norm: 1.5658602753961077
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.1996370008107071
        lstm_hidden_size: 16
      batch_size: 64
      n_epochs: 5
      clip_range: 0.4
