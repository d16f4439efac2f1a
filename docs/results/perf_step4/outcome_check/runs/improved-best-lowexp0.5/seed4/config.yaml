# skillseq train: the resolved configuration of this run; `train --config` takes it as a learner config
# (the run: section, this run's record, is ignored there: give --seed and --steps).
run:
  seed: 4
  steps: 10000
  git_revision: c9431563bc60e8a62c8c9581f9153b9e72183afa
  git_dirty: false
  inputs:
    learner: {path: "/work/main/results/outcome_check/configs/improved-best-lowexp0.5.yaml", fnv1a: "1ef32b793af7964e"}
    task: {path: "/work/main/data/task.yaml", fnv1a: "6569a4913198fe2d"}
    scene: {path: "/work/main/data/scenes/drawer.yaml", fnv1a: "b8ad311f52337058"}
    urdf: {path: "/work/main/data/robots/baxter/baxter_right_arm.urdf", fnv1a: "b527d769a03dff0a"}
  config: "/work/main/results/outcome_check/configs/improved-best-lowexp0.5.yaml"
method: improved
environment:
  kind: task
  task: "/work/main/data/task.yaml"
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
  state: skills
low_level:
  epsilon: 0.5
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
  exploration: gaussian
  noise: 0.2
  parameter_frame: object
  input_bounds: randomization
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
