# skillseq train: the resolved configuration of this run; `train --config` takes it as a learner config
# (the run: section, this run's record, is ignored there: give --seed and --steps).
run:
  seed: 4006
  steps: 16000
  git_revision: 905eda6cab0a8352178fe8fbf5f868be8b9b7032
  git_dirty: false
  inputs:
    learner: {path: "/work/main/docs/results/benchmark_grid/three_blocks/configs/contents-uniform-outcomes.yaml", fnv1a: "aa10b011d618f8de"}
    task: {path: "/work/main/data/tasks/three_blocks.yaml", fnv1a: "78883b7c379b35a0"}
    scene: {path: "/work/main/data/scenes/drawer.yaml", fnv1a: "bd155a8f1c1fc461"}
    urdf: {path: "/work/main/data/robots/baxter/baxter_right_arm.urdf", fnv1a: "b527d769a03dff0a"}
  config: "/work/main/docs/results/benchmark_grid/three_blocks/configs/contents-uniform-outcomes.yaml"
method: improved
environment:
  kind: task
  task: "/work/main/data/tasks/three_blocks.yaml"
  toy:
    tolerance: 0.05
    travel: 0.2
    max_steps: 10
    rewards:
      stage: [60, 70, 80, 100]
      invalid: -2
      collision: -8
high_level:
  epsilon: 0.15
  learning_rate: 0.1
  gamma: 0.9
  history: 0
  terminal: bootstrap
  state: skills_outcomes
low_level:
  epsilon: 0.15
  hidden: [32, 64, 32]
  activation: relu
  shared: true
  adam:
    learning_rate: 1e-04
    beta1: 0.9
    beta2: 0.999
    epsilon: 1e-08
  batch_size: 32
  epochs: 20
  undersample: true
  undersample_floor: 0
  steps_per_update: 40
  exploration: uniform
  noise: 0.2
  parameter_frame: object
  input_bounds: randomization
  input: target_contents
exploration:
  coin: 0.5
  high_updates: paper
eval:
  every: 3200
  episodes: 100
  seed_base: 5000000000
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
  adam:
    learning_rate: 3e-04
    beta1: 0.9
    beta2: 0.999
    epsilon: 1e-05
  schema_learning_rate: 0.01
checkpoint:
  every: 10
progress:
  every: 10
