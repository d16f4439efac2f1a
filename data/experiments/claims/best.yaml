# Issue 12: a guess at the most promising settings, not a measured optimum: the network
# learns theta relative to the object it acts on (so one constant offset per skill, not a map
# of the scene), explores around its own output (gaussian, 0.2 of the half box), sees inputs
# normalised by the ranges the scene samples, and trains a fixed 40 Adam steps per update.
# Against the default improved; improved-best-shifted moves every relative box off its
# target (task_shifted.yaml: the untrained network no longer starts near the oracle), which
# separates that prior from the rest; traditional with the same low level shows whether
# the improved scheme's edge survives a better low level.
#   skillseq compare --config data/experiments/claims/best.yaml -j 2 --out results/claims_best
# 20 runs of 10 000 steps (~10 min each on an idle core with 10-scene evaluations; the
# 20 evaluations on 50 scenes add up to 10 000 greedy skill calls a run). Not run yet. Schema: ../paper.yaml.
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 1000, episodes: 50}
jobs: 2
methods:
  - improved
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-shifted
    method: improved
    learner: {environment: {task: task_shifted.yaml}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: traditional-best
    method: traditional
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
figures:
  samples: [improved, improved-best, improved-best-shifted, traditional-best]
