# `make run`: a quick look at the comparison on 2 cores (3 seeds x 3 methods,
# 1200 steps each, -j 2). At dt = 4 ms a run takes ~100 s incl. evaluations;
# `make run` took 7 min 45 s in all (build up to date, another build sharing
# the machine). Schema of the keys: paper.yaml.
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
