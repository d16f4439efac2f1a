# The paper's four main methods at 5 seeds: the targets of issues 5 and 6
# (improved vs traditional exploration, PPO and task schema next to them).
#   skillseq compare --config data/experiments/core.yaml -j 2 --out results/core
# 20 runs of 10 000 steps; at dt = 4 ms one run takes ~10 min on an idle core.
# Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 500, episodes: 10}
jobs: 2
methods:
  - improved
  - traditional
  - ppo
  - schema
figures:
  samples: [improved, traditional]
