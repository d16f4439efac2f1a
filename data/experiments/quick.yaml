# `make run`: a quick look at the comparison on 2 cores (3 seeds x 3 methods,
# 1200 steps each, -j 2; measured about 12 minutes, see README "Experiments").
# Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 1200
seeds: [1, 2, 3]
eval: {every: 300, episodes: 10}
jobs: 2
methods:
  - improved
  - traditional
  - random
figures:
  samples: [improved, traditional]
