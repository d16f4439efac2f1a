# -j scaling: 4 independent runs, one process vs two
learner: ../../../data/experiments/learner.yaml
steps: 1000
seeds: [1, 2, 3, 4]
eval: {every: 500, episodes: 10}
methods:
  - traditional
