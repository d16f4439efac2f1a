# skillseq: variant 'improved' of /work/main/docs/results/perf_step4/outcome_check.yaml (base /work/main/data/experiments/learner.yaml)
method: improved
environment:
  kind: task
  task: /work/main/data/task.yaml
  toy:
    tolerance: 0.05
    travel: 0.2
    max_steps: 10
    rewards: {stage: [60, 70, 80, 100], invalid: -2, collision: -8}
high_level:
  epsilon: 0.15
  learning_rate: 0.1
  gamma: 0.9
  history: 0
  terminal: bootstrap
  state: skills
low_level:
  epsilon: 0.15
  hidden: [32, 64, 32]
  activation: relu
  shared: true
  adam: {learning_rate: 1.0e-4, beta1: 0.9, beta2: 0.999, epsilon: 1.0e-8}
  batch_size: 32
  epochs: 20
  undersample: true
  undersample_floor: 0
  steps_per_update: 0
  exploration: uniform
  noise: 0.2
  scarce_samples: 0
  scarce_epsilon: 0.9
  confirm_stages: 0
  confirm_min: 5
  parameter_frame: world
  input_bounds: workspace
  input: observation
  grid_skills: []
  grid_cells: 15
exploration:
  coin: 0.5
  high_updates: paper
eval:
  every: 2000
  episodes: 50
  seed_base: 1000000000
ppo:
  rollout_steps: 128
  minibatch_size: 64
  epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  entropy_coef: 0.01
  value_coef: 0.5
  max_grad_norm: 0.5
  normalize_advantages: true
  normalize_observations: true
  clip_observations: 10
  normalize_rewards: true
  clip_rewards: 10
  log_std_init: 0
  hidden: [32, 64, 32]
  activation: tanh
  adam: {learning_rate: 3.0e-4, beta1: 0.9, beta2: 0.999, epsilon: 1.0e-5}
  schema_learning_rate: 1.0e-2
checkpoint:
  every: 10
progress:
  every: 10
