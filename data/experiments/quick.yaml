# `make run`: a quick look at the comparison on 2 cores (3 seeds x 4 variants,
# 2000 steps each, -j 2): the paper's settings (improved, traditional) beside the
# best-known low level (improved-best: theta in the object's frame, gaussian
# exploration around the network's output taken with probability 0.5, inputs
# normalised by the scene's sampled ranges, 40 Adam steps per update;
# improved-best-lowexp0.5 of data/experiments/claims/best_lowexp.yaml),
# and random. The object frame's boxes are centred where the oracle aims:
# prior knowledge, tested by claims/best.yaml's shifted variant (README, Results).
# Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 2000
seeds: [1, 2, 3]
eval: {every: 500, episodes: 20}
jobs: 2
methods:
  - improved
  - traditional
  - name: improved-best
    method: improved
    learner: {low_level: {epsilon: 0.5, parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - random
figures:
  samples: [improved, traditional, improved-best]
