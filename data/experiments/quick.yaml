# `make run`: a quick look at the comparison on 2 cores (3 seeds x 3 methods,
# 1200 steps each, -j 2). Sized for ~10 env steps/s per process (a 2000-step
# train run took 191 s incl. evaluations): ~150 s per run, ~13 min in all. On a
# machine shared with other jobs (load ~7 on 2 cores) runs took 555-675 s each.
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
