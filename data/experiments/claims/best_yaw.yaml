# Issue 12, the stage-3 target: improved-best's failures start with a first Grasp that
# misses by about 1 cm, clustered by the block's yaw, which the paper's observation lacks
# (docs/results/claims_verdicts/analysis/). Here the learner also observes the yaw
# (claims/task_yaw.yaml: env.observe_block_yaw), with the plain and the outcome-marked
# skill history; claims/best_outcomes.yaml has both without the yaw at the same seeds.
#   skillseq compare --config data/experiments/claims/best_yaw.yaml -j 2 --out results/claims_best_yaw
# 10 runs of 10 000 steps (3-4 min each, two at a time: about 20 min on 2 idle cores).
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 2000, episodes: 50}
jobs: 2
methods:
  - name: improved-best-outcomes-yaw
    method: improved
    learner: {environment: {task: task_yaw.yaml}, high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-yaw
    method: improved
    learner: {environment: {task: task_yaw.yaml}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
figures:
  samples: [improved-best-outcomes-yaw, improved-best-yaw]
