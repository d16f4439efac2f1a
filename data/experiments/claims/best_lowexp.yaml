# Issue 12, the stage-3 target: in improved-best the Grasp's greedy offset sits about
# 0.8 cm off the block in y from the first episodes on, and only 7 % of the Grasp's
# positive samples come from exploratory draws (79 of 1200 in claims_verdicts' seed 1;
# their mean offset is 0.4 cm): the network mostly regresses on its own outputs, so a bias
# inside the success region persists. More exploratory draws, and wider ones, feed the
# regression samples that pull it toward the region's centre. improved-best (low-level
# epsilon 0.15, noise 0.2) is the paired control: same seeds, same scenes.
# Measured (docs/results.md): epsilon 0.5 lifts the Grasp (stage 2 0.952 -> 0.99) and meets
# the stage-3 target at seeds 1-5, but the greedy offset hardly moves (0.80 -> 0.72 cm): the
# pull toward the centre is not what the samples show.
#   skillseq compare --config data/experiments/claims/best_lowexp.yaml -j 2 --out results/claims_best_lowexp
# 30 runs of 10 000 steps (2-3 min each, two at a time: about 35 min on 2 idle cores); 10 seeds,
# so that a paired test can reach p < 0.05 (seeds 1-5 were run first, 6-10 added).
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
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
figures:
  samples: [improved-best, improved-best-lowexp0.5, improved-best-lowexp0.5-noise0.3]
