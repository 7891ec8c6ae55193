# Written by `lqbench tune`: the best hyperparameters per env, found with the same
# number of trials and steps per trial on each tuned env. A config uses them with
# `tuned: <path of this file, relative to the config's folder>` on its method.
learner: PPO
method: PPO-stack4
config: full
trials: 10
steps: 20000
seeds: [100, 101]
objective: log10 of the median over the tuning seeds of the final relative regret on the learning-curve
  episodes (lost and diverged episodes counted; below 1e-09 counts as 1e-09, not finite as 10^309)
studies:
  lqbench/DoubleIntegrator-v1:
    study: full/PPO-stack4/lqbench/DoubleIntegrator-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 9
    best_value: 0.40189805223858927
    cpu_seconds: 159.822
    wall_seconds: 299.521
  lqbench/GraphLaplacian-v0:
    study: full/PPO-stack4/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 7
    best_value: 1.960798312823129
    cpu_seconds: 90.663
    wall_seconds: 185.191
  lqbench/CartPole-v1:
    study: full/PPO-stack4/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 1
    best_value: 11.454330756135091
    cpu_seconds: 283.809
    wall_seconds: 487.976
  lqbench/MassSpringDamper-v1:
    study: full/PPO-stack4/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.3908059497238371
    cpu_seconds: 194.459
    wall_seconds: 195.849
  lqbench/MassSpringDamper6-v1:
    study: full/PPO-stack4/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 4
    best_value: -0.08444508663138885
    cpu_seconds: 207.825
    wall_seconds: 253.658
  lqbench/Quadrotor-v1:
    study: full/PPO-stack4/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 1
    best_value: 2.2651682035263017
    cpu_seconds: 160.037
    wall_seconds: 448.559
  lqbench/Spacecraft-v1:
    study: full/PPO-stack4/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 4
    best_value: 1.0433149473783923
    cpu_seconds: 481.899
    wall_seconds: 1334.388
  lqbench/ShearBuilding-v1:
    study: full/PPO-stack4/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 3
    best_value: -0.6637241373232782
    cpu_seconds: 595.19
    wall_seconds: 1590.869
  lqbench/Random-v0:
    study: full/PPO-stack4/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 3
    best_value: -0.21254850465358674
    cpu_seconds: 473.337
    wall_seconds: 1109.328
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/PPO-stack4/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: 1.8993567029424696
    cpu_seconds: 113.721
    wall_seconds: 202.473
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/PPO-stack4/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 6
    best_value: 3.4853628288737215
    cpu_seconds: 199.442
    wall_seconds: 415.468
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/PPO-stack4/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 7
    best_value: 3.6688598809043778
    cpu_seconds: 362.289
    wall_seconds: 664.772
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 1.1904878092230997e-05
      ent_coef: 1.6301740316740988e-07
      max_grad_norm: 3.5048144207381795
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.42986503704646917
      batch_size: 32
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 1.1904878092230997e-05
      ent_coef: 1.6301740316740988e-07
      max_grad_norm: 3.5048144207381795
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.42986503704646917
      batch_size: 32
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 1.1904878092230997e-05
      ent_coef: 1.6301740316740988e-07
      max_grad_norm: 3.5048144207381795
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.42986503704646917
      batch_size: 32
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 1.1904878092230997e-05
      ent_coef: 1.6301740316740988e-07
      max_grad_norm: 3.5048144207381795
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.42986503704646917
      batch_size: 32
      n_epochs: 10
      clip_range: 0.4
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 1.1904878092230997e-05
      ent_coef: 1.6301740316740988e-07
      max_grad_norm: 3.5048144207381795
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.42986503704646917
      batch_size: 32
      n_epochs: 10
      clip_range: 0.4
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0001399696359139156
      ent_coef: 2.31742982589236e-05
      max_grad_norm: 2.392873917934662
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.3091160997878396
      batch_size: 128
      n_epochs: 1
      clip_range: 0.1
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0001399696359139156
      ent_coef: 2.31742982589236e-05
      max_grad_norm: 2.392873917934662
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.3091160997878396
      batch_size: 128
      n_epochs: 1
      clip_range: 0.1
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0001399696359139156
      ent_coef: 2.31742982589236e-05
      max_grad_norm: 2.392873917934662
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.3091160997878396
      batch_size: 128
      n_epochs: 1
      clip_range: 0.1
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0001399696359139156
      ent_coef: 2.31742982589236e-05
      max_grad_norm: 2.392873917934662
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.3091160997878396
      batch_size: 128
      n_epochs: 1
      clip_range: 0.1
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.998
      gae_lambda: 0.98
      learning_rate: 0.0001399696359139156
      ent_coef: 2.31742982589236e-05
      max_grad_norm: 2.392873917934662
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.3091160997878396
      batch_size: 128
      n_epochs: 1
      clip_range: 0.1
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0005293460324820476
      ent_coef: 0.002199218246283304
      max_grad_norm: 1.773092040768112
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.6420426226744631
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 0.00010061819210274093
      ent_coef: 0.0001854569360000922
      max_grad_norm: 1.0065621724099354
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.49063510611041483
      batch_size: 128
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 0.00010061819210274093
      ent_coef: 0.0001854569360000922
      max_grad_norm: 1.0065621724099354
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.49063510611041483
      batch_size: 128
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 0.00010061819210274093
      ent_coef: 0.0001854569360000922
      max_grad_norm: 1.0065621724099354
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.49063510611041483
      batch_size: 128
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 0.00010061819210274093
      ent_coef: 0.0001854569360000922
      max_grad_norm: 1.0065621724099354
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.49063510611041483
      batch_size: 128
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 0.00010061819210274093
      ent_coef: 0.0001854569360000922
      max_grad_norm: 1.0065621724099354
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.49063510611041483
      batch_size: 128
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 1
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.00019630923044350071
      ent_coef: 1.1304073098187147e-07
      max_grad_norm: 2.6719593529475647
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.589509941059176
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 1
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.00019630923044350071
      ent_coef: 1.1304073098187147e-07
      max_grad_norm: 2.6719593529475647
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.589509941059176
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 1
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.00019630923044350071
      ent_coef: 1.1304073098187147e-07
      max_grad_norm: 2.6719593529475647
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.589509941059176
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 1
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.00019630923044350071
      ent_coef: 1.1304073098187147e-07
      max_grad_norm: 2.6719593529475647
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.589509941059176
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 1
    hyperparams:
      n_steps: 1024
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.00019630923044350071
      ent_coef: 1.1304073098187147e-07
      max_grad_norm: 2.6719593529475647
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -1.589509941059176
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 2
    hyperparams:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.00012124855982964482
      ent_coef: 7.073588439396497e-06
      max_grad_norm: 1.2751238931121516
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6858011073610193
      batch_size: 64
      n_epochs: 1
      clip_range: 0.2
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 4.028967335682267e-05
      ent_coef: 1.833398480670181e-05
      max_grad_norm: 3.147031906507237
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.6431187996016128
      batch_size: 16
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 4.028967335682267e-05
      ent_coef: 1.833398480670181e-05
      max_grad_norm: 3.147031906507237
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.6431187996016128
      batch_size: 16
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 4.028967335682267e-05
      ent_coef: 1.833398480670181e-05
      max_grad_norm: 3.147031906507237
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.6431187996016128
      batch_size: 16
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 4.028967335682267e-05
      ent_coef: 1.833398480670181e-05
      max_grad_norm: 3.147031906507237
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.6431187996016128
      batch_size: 16
      n_epochs: 1
      clip_range: 0.4
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 4.028967335682267e-05
      ent_coef: 1.833398480670181e-05
      max_grad_norm: 3.147031906507237
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.6431187996016128
      batch_size: 16
      n_epochs: 1
      clip_range: 0.4
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 4.946324462677178e-05
      ent_coef: 2.385657617085046e-07
      max_grad_norm: 1.1842288852024185
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -3.3531793850167566
      batch_size: 64
      n_epochs: 20
      clip_range: 0.4
  lqbench/Random-Det-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 1.7881444540117133e-05
      ent_coef: 0.00022716382307449935
      max_grad_norm: 0.3892394971404387
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.3037795803428027
      batch_size: 128
      n_epochs: 20
      clip_range: 0.2
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 1.7881444540117133e-05
      ent_coef: 0.00022716382307449935
      max_grad_norm: 0.3892394971404387
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.3037795803428027
      batch_size: 128
      n_epochs: 20
      clip_range: 0.2
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 1.7881444540117133e-05
      ent_coef: 0.00022716382307449935
      max_grad_norm: 0.3892394971404387
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.3037795803428027
      batch_size: 128
      n_epochs: 20
      clip_range: 0.2
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 1.7881444540117133e-05
      ent_coef: 0.00022716382307449935
      max_grad_norm: 0.3892394971404387
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.3037795803428027
      batch_size: 128
      n_epochs: 20
      clip_range: 0.2
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 1.0
      learning_rate: 1.7881444540117133e-05
      ent_coef: 0.00022716382307449935
      max_grad_norm: 0.3892394971404387
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.3037795803428027
      batch_size: 128
      n_epochs: 20
      clip_range: 0.2
  lqbench/MuJoCoCartPole-Finite-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.9
      learning_rate: 0.0005365453479703253
      ent_coef: 0.0003308581010116674
      max_grad_norm: 0.3106905923100938
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.021074462675187262
      batch_size: 256
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.9
      learning_rate: 0.0005365453479703253
      ent_coef: 0.0003308581010116674
      max_grad_norm: 0.3106905923100938
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.021074462675187262
      batch_size: 256
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.9
      learning_rate: 0.0005365453479703253
      ent_coef: 0.0003308581010116674
      max_grad_norm: 0.3106905923100938
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.021074462675187262
      batch_size: 256
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.9
      learning_rate: 0.0005365453479703253
      ent_coef: 0.0003308581010116674
      max_grad_norm: 0.3106905923100938
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.021074462675187262
      batch_size: 256
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.9
      learning_rate: 0.0005365453479703253
      ent_coef: 0.0003308581010116674
      max_grad_norm: 0.3106905923100938
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.021074462675187262
      batch_size: 256
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.98
      learning_rate: 2.377431766539596e-05
      ent_coef: 4.791616899159842e-07
      max_grad_norm: 0.6589975144638383
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.9805094111695614
      batch_size: 32
      n_epochs: 5
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.98
      learning_rate: 2.377431766539596e-05
      ent_coef: 4.791616899159842e-07
      max_grad_norm: 0.6589975144638383
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.9805094111695614
      batch_size: 32
      n_epochs: 5
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.98
      learning_rate: 2.377431766539596e-05
      ent_coef: 4.791616899159842e-07
      max_grad_norm: 0.6589975144638383
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.9805094111695614
      batch_size: 32
      n_epochs: 5
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 8
    hyperparams:
      n_steps: 128
      gamma: 0.98
      gae_lambda: 0.98
      learning_rate: 2.377431766539596e-05
      ent_coef: 4.791616899159842e-07
      max_grad_norm: 0.6589975144638383
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -1.9805094111695614
      batch_size: 32
      n_epochs: 5
      clip_range: 0.1
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00012835498657947058
      ent_coef: 0.0022226992030302023
      max_grad_norm: 0.4085217818035378
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.4744767568569076
      batch_size: 16
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00012835498657947058
      ent_coef: 0.0022226992030302023
      max_grad_norm: 0.4085217818035378
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.4744767568569076
      batch_size: 16
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00012835498657947058
      ent_coef: 0.0022226992030302023
      max_grad_norm: 0.4085217818035378
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.4744767568569076
      batch_size: 16
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00012835498657947058
      ent_coef: 0.0022226992030302023
      max_grad_norm: 0.4085217818035378
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: Tanh
        log_std_init: -0.4744767568569076
      batch_size: 16
      n_epochs: 20
      clip_range: 0.3
