# The confirmatory claims study (issue 27). Its hypotheses, tests and seeds
# are pre-registered in confirm_prereg.yaml beside this file, committed before
# any of its runs; this is the experiment that runs them. Nothing here may
# change once the first run exists (tests/claims_confirm_check.py checks every
# run's revision descends from the pre-registration's commit and that neither
# file changed since).
#
# Fresh seeds (1001-1016: never used before), a fresh evaluation scene set
# (seed_base 2000000000, 100 scenes: the exploratory studies used 1000000000
# and 50), every variant at every seed, so every comparison pairs by seed and by
# scene. The best-known low level is frozen as claims/verdicts.yaml's
# improved-best (object frame, gaussian draws around the network's output at
# noise 0.2, inputs normalised by the scene's ranges, 40 Adam steps per
# update): the study measures it, it does not tune it.
#
#   build/bin/skillseq compare --config data/experiments/claims/confirm.yaml -j 2 --out results/claims_confirm
learner: ../learner.yaml
steps: 10000
seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
eval: {every: 2000, episodes: 100, seed_base: 2000000000}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: traditional-best
    method: traditional
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-no-undersampling
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, undersample: false}}
  - {name: ppo, method: ppo}
  - {name: schema, method: schema}
  - {name: random, method: random}
figures:
  samples: [improved-best, traditional-best]
  undersampling: [improved-best, improved-best-no-undersampling]
