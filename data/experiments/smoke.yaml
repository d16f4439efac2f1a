# A tiny experiment for tests (tests/bench_test.cpp): 2 methods x 2 seeds x 30 steps,
# about a minute on one core. Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 30
seeds: [1, 2]
eval: {every: 15, episodes: 2}
jobs: 1
methods:
  - improved
  - traditional
figures:
  samples: [improved, traditional]
