# Issue 12: the study that decides the claims table (`skillseq claims`), sized to the
# 2-core machine. The paper's method (Algorithm 2, under-sampling, Q on the skill history)
# runs with best.yaml's low level at 10 seeds, beside the two variants that differ from it
# in one thing: the exploration scheme (claim 2, Fig. 6) and under-sampling at an equal
# gradient budget (claim 4, Fig. 7). With every seed paired, the exact sign-flip test can
# reach p = 2/2^10; at 5 seeds it could never go below 0.0625. The baselines (claims 1, 3
# and 5) run 3 seeds: they are unpaired against the 10 (Welch), which is enough to tell
# 0.9 from 0, and the paired schema-against-PPO row is inconclusive unless both agree on
# every seed. The paper's own settings (improved, traditional, and improved without
# under-sampling) run 10 seeds too, for claims 1-4 in that regime. Seed-major order: a
# study stopped early has every variant at its first seeds.
#   skillseq compare --config data/experiments/claims/verdicts.yaml -j 2 --out results/claims_verdicts
#   skillseq claims results/claims_verdicts
# 69 runs of 10 000 steps (3-4 min each, two at a time: about 2 h on 2 cores).
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
eval: {every: 2000, episodes: 50}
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
  - improved
  - traditional
  - name: improved-no-undersampling
    method: improved
    learner: {low_level: {undersample: false}}
  - {name: schema, method: schema, seeds: [1, 2, 3]}
  - {name: ppo, method: ppo, seeds: [1, 2, 3]}
  - {name: random, method: random, seeds: [1, 2, 3]}
figures:
  samples: [improved-best, traditional-best, improved, traditional]
  undersampling: [improved-best, improved-best-no-undersampling, improved, improved-no-undersampling]
