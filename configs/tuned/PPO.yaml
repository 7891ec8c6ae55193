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
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 3
    best_value: -0.5557435451452359
    cpu_seconds: 173.451
    wall_seconds: 244.3
  lqbench/GraphLaplacian-v0:
    study: full/PPO/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 7
    best_value: 1.1674825025488405
    cpu_seconds: 504.883
    wall_seconds: 802.514
  lqbench/CartPole-v1:
    study: full/PPO/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 1
    best_value: 1.5093375268947495
    cpu_seconds: 190.375
    wall_seconds: 251.446
  lqbench/MassSpringDamper-v1:
    study: full/PPO/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.654967246822171
    cpu_seconds: 462.298
    wall_seconds: 1002.872
  lqbench/MassSpringDamper6-v1:
    study: full/PPO/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 4
    best_value: 0.0632934883058848
    cpu_seconds: 449.544
    wall_seconds: 452.604
  lqbench/Quadrotor-v1:
    study: full/PPO/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 1
    best_value: 1.5116042423845586
    cpu_seconds: 742.943
    wall_seconds: 746.555
  lqbench/Spacecraft-v1:
    study: full/PPO/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 1
    best_value: 1.0370323008240099
    cpu_seconds: 158.126
    wall_seconds: 214.496
  lqbench/ShearBuilding-v1:
    study: full/PPO/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 6
    pruned: 4
    failed: 0
    best_trial: 4
    best_value: -0.6821609298470642
    cpu_seconds: 270.851
    wall_seconds: 487.006
  lqbench/Random-v0:
    study: full/PPO/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 0
    best_value: -0.788926595571817
    cpu_seconds: 228.358
    wall_seconds: 323.305
  lqbench/MuJoCoCartPole-Wide-v0:
    study: full/PPO/lqbench/MuJoCoCartPole-Wide-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: 1.1900816361757844
    cpu_seconds: 365.568
    wall_seconds: 533.512
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    study: full/PPO/lqbench/MuJoCoInvertedPendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 6
    best_value: 0.5884491105669456
    cpu_seconds: 289.392
    wall_seconds: 582.183
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    study: full/PPO/lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 2
    best_value: 3.658099114553604
    cpu_seconds: 363.104
    wall_seconds: 555.646
  lqbench/MuJoCoHumanoid-v1:
    study: full/PPO/lqbench/MuJoCoHumanoid-v1
    storage: runs/tuning/full.db
    complete: 7
    pruned: 3
    failed: 0
    best_trial: 8
    best_value: 6.648866230602352
    cpu_seconds: 636.373
    wall_seconds: 672.762
envs:
  lqbench/DoubleIntegrator-Det-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 0.9
      learning_rate: 0.00038344023934183365
      ent_coef: 0.01656222070038347
      max_grad_norm: 0.538420231652445
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.9563154031882464
      batch_size: 1024
      n_epochs: 5
      clip_range: 0.3
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 0.9
      learning_rate: 0.00038344023934183365
      ent_coef: 0.01656222070038347
      max_grad_norm: 0.538420231652445
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.9563154031882464
      batch_size: 1024
      n_epochs: 5
      clip_range: 0.3
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 0.9
      learning_rate: 0.00038344023934183365
      ent_coef: 0.01656222070038347
      max_grad_norm: 0.538420231652445
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.9563154031882464
      batch_size: 1024
      n_epochs: 5
      clip_range: 0.3
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 0.9
      learning_rate: 0.00038344023934183365
      ent_coef: 0.01656222070038347
      max_grad_norm: 0.538420231652445
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.9563154031882464
      batch_size: 1024
      n_epochs: 5
      clip_range: 0.3
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 4
    hyperparams:
      n_steps: 1024
      gamma: 0.999
      gae_lambda: 0.9
      learning_rate: 0.00038344023934183365
      ent_coef: 0.01656222070038347
      max_grad_norm: 0.538420231652445
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.9563154031882464
      batch_size: 1024
      n_epochs: 5
      clip_range: 0.3
  lqbench/GraphLaplacian-Det-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 7.22283734770403e-05
      ent_coef: 1.0561979220780553e-07
      max_grad_norm: 2.6090067449860834
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.27473615975842813
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 7.22283734770403e-05
      ent_coef: 1.0561979220780553e-07
      max_grad_norm: 2.6090067449860834
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.27473615975842813
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 7.22283734770403e-05
      ent_coef: 1.0561979220780553e-07
      max_grad_norm: 2.6090067449860834
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.27473615975842813
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 7.22283734770403e-05
      ent_coef: 1.0561979220780553e-07
      max_grad_norm: 2.6090067449860834
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.27473615975842813
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 7.22283734770403e-05
      ent_coef: 1.0561979220780553e-07
      max_grad_norm: 2.6090067449860834
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.27473615975842813
      batch_size: 256
      n_epochs: 20
      clip_range: 0.2
  lqbench/CartPole-Box-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-Det-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 1
    hyperparams:
      n_steps: 32
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.0006832960962522627
      ent_coef: 8.786741676562821e-08
      max_grad_norm: 0.6180613085638927
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.2880257034936795
      batch_size: 32
      n_epochs: 10
      clip_range: 0.1
  lqbench/MassSpringDamper-Det-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.00022721568866928613
      ent_coef: 0.046038056691327454
      max_grad_norm: 2.1505555443973727
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.45104945610962477
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.00022721568866928613
      ent_coef: 0.046038056691327454
      max_grad_norm: 2.1505555443973727
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.45104945610962477
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper-PO-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.00022721568866928613
      ent_coef: 0.046038056691327454
      max_grad_norm: 2.1505555443973727
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.45104945610962477
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper-Sat-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.00022721568866928613
      ent_coef: 0.046038056691327454
      max_grad_norm: 2.1505555443973727
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.45104945610962477
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.00022721568866928613
      ent_coef: 0.046038056691327454
      max_grad_norm: 2.1505555443973727
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.45104945610962477
      batch_size: 8
      n_epochs: 10
      clip_range: 0.3
  lqbench/MassSpringDamper6-Det-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.00011481973476793009
      ent_coef: 5.59264106584445e-06
      max_grad_norm: 1.8265201976036192
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.6951165711789367
      batch_size: 16
      n_epochs: 1
      clip_range: 0.3
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.00011481973476793009
      ent_coef: 5.59264106584445e-06
      max_grad_norm: 1.8265201976036192
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.6951165711789367
      batch_size: 16
      n_epochs: 1
      clip_range: 0.3
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.00011481973476793009
      ent_coef: 5.59264106584445e-06
      max_grad_norm: 1.8265201976036192
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.6951165711789367
      batch_size: 16
      n_epochs: 1
      clip_range: 0.3
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.00011481973476793009
      ent_coef: 5.59264106584445e-06
      max_grad_norm: 1.8265201976036192
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.6951165711789367
      batch_size: 16
      n_epochs: 1
      clip_range: 0.3
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.92
      learning_rate: 0.00011481973476793009
      ent_coef: 5.59264106584445e-06
      max_grad_norm: 1.8265201976036192
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.6951165711789367
      batch_size: 16
      n_epochs: 1
      clip_range: 0.3
  lqbench/Quadrotor-Box-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Quadrotor-Det-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 8
    hyperparams:
      n_steps: 256
      gamma: 0.98
      gae_lambda: 0.92
      learning_rate: 0.0002075604825979022
      ent_coef: 1.7934568679856073e-06
      max_grad_norm: 1.2838666658999158
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.36100108858712376
      batch_size: 8
      n_epochs: 5
      clip_range: 0.2
  lqbench/Spacecraft-Det-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0002840854795860759
      ent_coef: 0.016021176898463087
      max_grad_norm: 0.3098316793870285
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.8590081348527159
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0002840854795860759
      ent_coef: 0.016021176898463087
      max_grad_norm: 0.3098316793870285
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.8590081348527159
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0002840854795860759
      ent_coef: 0.016021176898463087
      max_grad_norm: 0.3098316793870285
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.8590081348527159
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0002840854795860759
      ent_coef: 0.016021176898463087
      max_grad_norm: 0.3098316793870285
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.8590081348527159
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0002840854795860759
      ent_coef: 0.016021176898463087
      max_grad_norm: 0.3098316793870285
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.8590081348527159
      batch_size: 256
      n_epochs: 20
      clip_range: 0.1
  lqbench/ShearBuilding-Box-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/ShearBuilding-Det-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 1
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.8
      learning_rate: 0.0017090465710835087
      ent_coef: 1.3076231879218492e-08
      max_grad_norm: 0.6148956395487037
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -3.6917859363226166
      batch_size: 64
      n_epochs: 10
      clip_range: 0.2
  lqbench/Random-Det-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 1.0
      learning_rate: 0.0003748763147748858
      ent_coef: 4.1050633496253536e-08
      max_grad_norm: 4.045541207571801
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.896657500284685
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 1.0
      learning_rate: 0.0003748763147748858
      ent_coef: 4.1050633496253536e-08
      max_grad_norm: 4.045541207571801
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.896657500284685
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/Random-PO-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 1.0
      learning_rate: 0.0003748763147748858
      ent_coef: 4.1050633496253536e-08
      max_grad_norm: 4.045541207571801
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.896657500284685
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/Random-Sat-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 1.0
      learning_rate: 0.0003748763147748858
      ent_coef: 4.1050633496253536e-08
      max_grad_norm: 4.045541207571801
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.896657500284685
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/Random-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 4
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 1.0
      learning_rate: 0.0003748763147748858
      ent_coef: 4.1050633496253536e-08
      max_grad_norm: 4.045541207571801
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: -0.896657500284685
      batch_size: 8
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoCartPole-Finite-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0004851732072285202
      ent_coef: 4.652812471456056e-07
      max_grad_norm: 0.3352932043447585
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6650694497583067
      batch_size: 8
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-PO-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0004851732072285202
      ent_coef: 4.652812471456056e-07
      max_grad_norm: 0.3352932043447585
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6650694497583067
      batch_size: 8
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-Sat-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0004851732072285202
      ent_coef: 4.652812471456056e-07
      max_grad_norm: 0.3352932043447585
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6650694497583067
      batch_size: 8
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-Wide-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0004851732072285202
      ent_coef: 4.652812471456056e-07
      max_grad_norm: 0.3352932043447585
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6650694497583067
      batch_size: 8
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoCartPole-v0:
    tuned_on: lqbench/MuJoCoCartPole-Wide-v0
    n_envs: 4
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0004851732072285202
      ent_coef: 4.652812471456056e-07
      max_grad_norm: 0.3352932043447585
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.6650694497583067
      batch_size: 8
      n_epochs: 20
      clip_range: 0.3
  lqbench/MuJoCoInvertedPendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.00040074712388384173
      ent_coef: 6.684680186594452e-05
      max_grad_norm: 1.3182219536611022
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -1.743338615113197
      batch_size: 16
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.00040074712388384173
      ent_coef: 6.684680186594452e-05
      max_grad_norm: 1.3182219536611022
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -1.743338615113197
      batch_size: 16
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.00040074712388384173
      ent_coef: 6.684680186594452e-05
      max_grad_norm: 1.3182219536611022
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -1.743338615113197
      batch_size: 16
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoInvertedPendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedPendulum-Wide-v0
    n_envs: 1
    hyperparams:
      n_steps: 128
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.00040074712388384173
      ent_coef: 6.684680186594452e-05
      max_grad_norm: 1.3182219536611022
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -1.743338615113197
      batch_size: 16
      n_epochs: 10
      clip_range: 0.1
  lqbench/MuJoCoInvertedDoublePendulum-Finite-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.00016525568520486854
      ent_coef: 1.625519629050945e-08
      max_grad_norm: 1.5203494405531763
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -2.8600906927899366
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoInvertedDoublePendulum-PO-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.00016525568520486854
      ent_coef: 1.625519629050945e-08
      max_grad_norm: 1.5203494405531763
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -2.8600906927899366
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoInvertedDoublePendulum-Wide-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.00016525568520486854
      ent_coef: 1.625519629050945e-08
      max_grad_norm: 1.5203494405531763
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -2.8600906927899366
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoInvertedDoublePendulum-v0:
    tuned_on: lqbench/MuJoCoInvertedDoublePendulum-Wide-v0
    n_envs: 2
    hyperparams:
      n_steps: 64
      gamma: 0.98
      gae_lambda: 0.95
      learning_rate: 0.00016525568520486854
      ent_coef: 1.625519629050945e-08
      max_grad_norm: 1.5203494405531763
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -2.8600906927899366
      batch_size: 8
      n_epochs: 10
      clip_range: 0.2
  lqbench/MuJoCoHumanoid-v1:
    tuned_on: lqbench/MuJoCoHumanoid-v1
    n_envs: 4
    hyperparams:
      n_steps: 256
      gamma: 0.99
      gae_lambda: 0.95
      learning_rate: 0.0006918443777912086
      ent_coef: 2.3566660284709743e-07
      max_grad_norm: 1.9622602217689245
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -2.032487168563005
      batch_size: 128
      n_epochs: 20
      clip_range: 0.3
