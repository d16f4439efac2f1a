# Issue 25's outcome check after physics.carry rigid became the default (the
# held block rides the hand; 64af240): claims/best_lowexp.yaml's three variants and
# claims/verdicts.yaml's improved and traditional (the paper's stated
# settings), seeds 1-5, their 10 000 steps and 50-scene evaluations every
# 2 000 steps. Their stage-4 levels are compared with the committed ones
# (docs/results/claims_best_lowexp, docs/results/claims_verdicts) in
# docs/performance.md.
learner: ../../../data/experiments/learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 2000, episodes: 50}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-lowexp0.5
    method: improved
    learner: {low_level: {epsilon: 0.5, parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-lowexp0.5-noise0.3
    method: improved
    learner: {low_level: {epsilon: 0.5, parameter_frame: object, exploration: gaussian, noise: 0.3, input_bounds: randomization, steps_per_update: 40}}
  - improved
  - traditional
