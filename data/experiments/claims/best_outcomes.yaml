# Issue 12, the stage-3 target (>= 0.95): what limits improved-best is a first Grasp that
# closes on nothing, after which the skill-history Q pushes the drawer shut and the later Put
# is unreachable (docs/results/claims_verdicts/analysis/). With state skills_outcomes the
# high level sees that the Grasp reached no stage, so it can choose differently after a miss.
# improved-best is verdicts.yaml's variant, rerun here as the paired control (same seeds,
# same scenes).
#   skillseq compare --config data/experiments/claims/best_outcomes.yaml -j 2 --out results/claims_best_outcomes
# 10 runs of 10 000 steps (3-4 min each, two at a time: about 20 min on 2 idle cores).
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 2000, episodes: 50}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
figures:
  samples: [improved-best, improved-best-outcomes]
