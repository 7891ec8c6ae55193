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
    best_value: -0.06397824369637131
    cpu_seconds: 129.329
    wall_seconds: 127.203
  lqbench/GraphLaplacian-v0:
    study: full/A2C/lqbench/GraphLaplacian-v0
    storage: runs/tuning/full.db
    complete: 5
    pruned: 5
    failed: 0
    best_trial: 1
    best_value: -0.12687564471977925
    cpu_seconds: 113.017
    wall_seconds: 147.082
  lqbench/CartPole-v1:
    study: full/A2C/lqbench/CartPole-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 5
    best_value: 14.231468766747545
    cpu_seconds: 133.13
    wall_seconds: 135.426
  lqbench/MassSpringDamper-v1:
    study: full/A2C/lqbench/MassSpringDamper-v1
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 8
    best_value: -0.4904393924209082
    cpu_seconds: 126.69
    wall_seconds: 125.168
  lqbench/MassSpringDamper6-v1:
    study: full/A2C/lqbench/MassSpringDamper6-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 5
    best_value: 0.05154303837668504
    cpu_seconds: 143.773
    wall_seconds: 221.538
  lqbench/Quadrotor-v1:
    study: full/A2C/lqbench/Quadrotor-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 7
    best_value: 2.206516963372122
    cpu_seconds: 169.067
    wall_seconds: 282.903
  lqbench/Spacecraft-v1:
    study: full/A2C/lqbench/Spacecraft-v1
    storage: runs/tuning/full.db
    complete: 10
    pruned: 0
    failed: 0
    best_trial: 9
    best_value: 1.0318860096390103
    cpu_seconds: 142.902
    wall_seconds: 224.673
  lqbench/ShearBuilding-v1:
    study: full/A2C/lqbench/ShearBuilding-v1
    storage: runs/tuning/full.db
    complete: 9
    pruned: 1
    failed: 0
    best_trial: 9
    best_value: -0.5589306739436076
    cpu_seconds: 204.178
    wall_seconds: 355.023
  lqbench/Random-v0:
    study: full/A2C/lqbench/Random-v0
    storage: runs/tuning/full.db
    complete: 8
    pruned: 2
    failed: 0
    best_trial: 3
    best_value: -0.6610399653382829
    cpu_seconds: 250.368
    wall_seconds: 516.958
envs:
  lqbench/DoubleIntegrator-Finite-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 2
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00024280570878816238
      ent_coef: 1.2338178369077648e-07
      max_grad_norm: 0.4279884412385664
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.8756293096217349
      vf_coef: 0.6403865689258225
      normalize_advantage: true
  lqbench/DoubleIntegrator-PO-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 2
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00024280570878816238
      ent_coef: 1.2338178369077648e-07
      max_grad_norm: 0.4279884412385664
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.8756293096217349
      vf_coef: 0.6403865689258225
      normalize_advantage: true
  lqbench/DoubleIntegrator-Sat-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 2
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00024280570878816238
      ent_coef: 1.2338178369077648e-07
      max_grad_norm: 0.4279884412385664
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.8756293096217349
      vf_coef: 0.6403865689258225
      normalize_advantage: true
  lqbench/DoubleIntegrator-v1:
    tuned_on: lqbench/DoubleIntegrator-v1
    n_envs: 2
    hyperparams:
      n_steps: 16
      gamma: 0.999
      gae_lambda: 0.92
      learning_rate: 0.00024280570878816238
      ent_coef: 1.2338178369077648e-07
      max_grad_norm: 0.4279884412385664
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -0.8756293096217349
      vf_coef: 0.6403865689258225
      normalize_advantage: true
  lqbench/GraphLaplacian-Finite-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 16
      gamma: 0.998
      gae_lambda: 0.95
      learning_rate: 0.0005648271197730963
      ent_coef: 2.80893790954204e-07
      max_grad_norm: 0.514070478614307
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.39766675942446117
      vf_coef: 0.5222589761355116
      normalize_advantage: true
  lqbench/GraphLaplacian-PO-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 16
      gamma: 0.998
      gae_lambda: 0.95
      learning_rate: 0.0005648271197730963
      ent_coef: 2.80893790954204e-07
      max_grad_norm: 0.514070478614307
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.39766675942446117
      vf_coef: 0.5222589761355116
      normalize_advantage: true
  lqbench/GraphLaplacian-Sat-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 16
      gamma: 0.998
      gae_lambda: 0.95
      learning_rate: 0.0005648271197730963
      ent_coef: 2.80893790954204e-07
      max_grad_norm: 0.514070478614307
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.39766675942446117
      vf_coef: 0.5222589761355116
      normalize_advantage: true
  lqbench/GraphLaplacian-v0:
    tuned_on: lqbench/GraphLaplacian-v0
    n_envs: 4
    hyperparams:
      n_steps: 16
      gamma: 0.998
      gae_lambda: 0.95
      learning_rate: 0.0005648271197730963
      ent_coef: 2.80893790954204e-07
      max_grad_norm: 0.514070478614307
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: ReLU
        log_std_init: -0.39766675942446117
      vf_coef: 0.5222589761355116
      normalize_advantage: true
  lqbench/CartPole-Finite-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.0013048394226761884
      ent_coef: 1.531554923829108e-07
      max_grad_norm: 1.3748057734147823
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.356755378128297
      vf_coef: 0.597337278987789
      normalize_advantage: true
  lqbench/CartPole-PO-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.0013048394226761884
      ent_coef: 1.531554923829108e-07
      max_grad_norm: 1.3748057734147823
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.356755378128297
      vf_coef: 0.597337278987789
      normalize_advantage: true
  lqbench/CartPole-Sat-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.0013048394226761884
      ent_coef: 1.531554923829108e-07
      max_grad_norm: 1.3748057734147823
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.356755378128297
      vf_coef: 0.597337278987789
      normalize_advantage: true
  lqbench/CartPole-v1:
    tuned_on: lqbench/CartPole-v1
    n_envs: 2
    hyperparams:
      n_steps: 1024
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 0.0013048394226761884
      ent_coef: 1.531554923829108e-07
      max_grad_norm: 1.3748057734147823
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -1.356755378128297
      vf_coef: 0.597337278987789
      normalize_advantage: true
  lqbench/MassSpringDamper-Finite-v1:
    tuned_on: lqbench/MassSpringDamper-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.95
      learning_rate: 9.921500249739391e-05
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
      learning_rate: 9.921500249739391e-05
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
      learning_rate: 9.921500249739391e-05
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
      learning_rate: 9.921500249739391e-05
      ent_coef: 1.0811873007957751e-05
      max_grad_norm: 0.8057539000078987
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: 0.9982129801869917
      vf_coef: 0.1867151523329246
      normalize_advantage: false
  lqbench/MassSpringDamper6-Finite-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 8
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0001917219675050149
      ent_coef: 4.4709276638366574e-05
      max_grad_norm: 0.6490960810421488
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.08007138848911821
      vf_coef: 0.34704320754004825
      normalize_advantage: false
  lqbench/MassSpringDamper6-PO-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 8
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0001917219675050149
      ent_coef: 4.4709276638366574e-05
      max_grad_norm: 0.6490960810421488
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.08007138848911821
      vf_coef: 0.34704320754004825
      normalize_advantage: false
  lqbench/MassSpringDamper6-Sat-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 8
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0001917219675050149
      ent_coef: 4.4709276638366574e-05
      max_grad_norm: 0.6490960810421488
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.08007138848911821
      vf_coef: 0.34704320754004825
      normalize_advantage: false
  lqbench/MassSpringDamper6-v1:
    tuned_on: lqbench/MassSpringDamper6-v1
    n_envs: 8
    hyperparams:
      n_steps: 32
      gamma: 0.995
      gae_lambda: 0.98
      learning_rate: 0.0001917219675050149
      ent_coef: 4.4709276638366574e-05
      max_grad_norm: 0.6490960810421488
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: -0.08007138848911821
      vf_coef: 0.34704320754004825
      normalize_advantage: false
  lqbench/Quadrotor-Finite-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0007029194804727708
      ent_coef: 0.0016210384600902348
      max_grad_norm: 3.355396369282488
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.05369482389393876
      vf_coef: 0.839504917802287
      normalize_advantage: false
  lqbench/Quadrotor-PO-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0007029194804727708
      ent_coef: 0.0016210384600902348
      max_grad_norm: 3.355396369282488
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.05369482389393876
      vf_coef: 0.839504917802287
      normalize_advantage: false
  lqbench/Quadrotor-Sat-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0007029194804727708
      ent_coef: 0.0016210384600902348
      max_grad_norm: 3.355396369282488
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.05369482389393876
      vf_coef: 0.839504917802287
      normalize_advantage: false
  lqbench/Quadrotor-v1:
    tuned_on: lqbench/Quadrotor-v1
    n_envs: 4
    hyperparams:
      n_steps: 64
      gamma: 0.995
      gae_lambda: 0.92
      learning_rate: 0.0007029194804727708
      ent_coef: 0.0016210384600902348
      max_grad_norm: 3.355396369282488
      policy_kwargs:
        net_arch: [64, 64]
        activation_fn: Tanh
        log_std_init: -0.05369482389393876
      vf_coef: 0.839504917802287
      normalize_advantage: false
  lqbench/Spacecraft-Finite-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.0010936310329948866
      ent_coef: 1.1410882956463168e-06
      max_grad_norm: 0.4415242008381016
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.9637986850372986
      vf_coef: 0.7948889719357262
      normalize_advantage: true
  lqbench/Spacecraft-PO-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.0010936310329948866
      ent_coef: 1.1410882956463168e-06
      max_grad_norm: 0.4415242008381016
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.9637986850372986
      vf_coef: 0.7948889719357262
      normalize_advantage: true
  lqbench/Spacecraft-Sat-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.0010936310329948866
      ent_coef: 1.1410882956463168e-06
      max_grad_norm: 0.4415242008381016
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.9637986850372986
      vf_coef: 0.7948889719357262
      normalize_advantage: true
  lqbench/Spacecraft-v1:
    tuned_on: lqbench/Spacecraft-v1
    n_envs: 8
    hyperparams:
      n_steps: 512
      gamma: 0.99
      gae_lambda: 0.98
      learning_rate: 0.0010936310329948866
      ent_coef: 1.1410882956463168e-06
      max_grad_norm: 0.4415242008381016
      policy_kwargs:
        net_arch: [64]
        activation_fn: Tanh
        log_std_init: 0.9637986850372986
      vf_coef: 0.7948889719357262
      normalize_advantage: true
  lqbench/ShearBuilding-Finite-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 0.0011872067675450103
      ent_coef: 0.007061111906365129
      max_grad_norm: 2.0950320169756322
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.09160683158611715
      vf_coef: 0.12028397694521799
      normalize_advantage: false
  lqbench/ShearBuilding-PO-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 0.0011872067675450103
      ent_coef: 0.007061111906365129
      max_grad_norm: 2.0950320169756322
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.09160683158611715
      vf_coef: 0.12028397694521799
      normalize_advantage: false
  lqbench/ShearBuilding-Sat-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 0.0011872067675450103
      ent_coef: 0.007061111906365129
      max_grad_norm: 2.0950320169756322
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.09160683158611715
      vf_coef: 0.12028397694521799
      normalize_advantage: false
  lqbench/ShearBuilding-v1:
    tuned_on: lqbench/ShearBuilding-v1
    n_envs: 8
    hyperparams:
      n_steps: 64
      gamma: 0.99
      gae_lambda: 0.9
      learning_rate: 0.0011872067675450103
      ent_coef: 0.007061111906365129
      max_grad_norm: 2.0950320169756322
      policy_kwargs:
        net_arch: [64]
        activation_fn: ReLU
        log_std_init: 0.09160683158611715
      vf_coef: 0.12028397694521799
      normalize_advantage: false
  lqbench/Random-Finite-v0:
    tuned_on: lqbench/Random-v0
    n_envs: 1
    hyperparams:
      n_steps: 8
      gamma: 0.98
      gae_lambda: 0.8
      learning_rate: 0.0002798113448844715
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
      learning_rate: 0.0002798113448844715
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
      learning_rate: 0.0002798113448844715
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
      learning_rate: 0.0002798113448844715
      ent_coef: 0.0019285233847432194
      max_grad_norm: 3.906484007615028
      policy_kwargs:
        net_arch: [256, 256]
        activation_fn: ReLU
        log_std_init: -3.5885269463512173
      vf_coef: 0.1601365929615035
      normalize_advantage: false
