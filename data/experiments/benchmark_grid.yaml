# The family benchmark's third follow-up on three_blocks (issue 28), declared
# here before its first run; its runs go to docs/results/benchmark_grid/.
#
#   build/bin/skillseq compare --config data/experiments/benchmark_grid.yaml -j 2 --out docs/results/benchmark_grid
#
# Why: the low level regresses Put's theta onto the mean of its positive
# samples; a second or third block's successful puts lie on both sides of
# what the drawer holds, so the mean lies on a block. A grid head for Put
# (low_level.grid_skills [put]: the most probable cell of a grid over the put
# box, trained by cross-entropy) with coarse cells (grid_cells 5: 2.8 cm, so
# the few positives of the third put share cells) was chosen on the tenth
# pilot (docs/results/benchmark_pilot/grid_coarse.yaml; selection seeds
# 901-904, scenes from 3000000000): 0.80, 0.96, 0.54, 0.78 (mean 0.77)
# against contents-uniform-outcomes' 0.34, 0.54, 0.64, 0.52 (0.51). It is the
# best of ten pilots, so that number is optimistic.
#
# Design, fixed before any run:
# - Task three_blocks; the benchmark's budget rule (16 000 env steps) and
#   evaluation (100 scenes from 5000000000, 5 points); training seeds
#   4006-4010, never used (the benchmark used 3001-3005, the follow-ups and
#   the control 3001-3005 and 4001-4005, the pilots 901-904).
# - Variants: contents-uniform-outcomes-grid5 (the tested one) and
#   contents-uniform-outcomes (the second follow-up's best, the control),
#   identical but for grid_skills and grid_cells.
# - Reported: final-stage success (drawer_closed) per seed, means with 95 %
#   t-intervals, the paired difference to the control.
# - One test at alpha 0.05: H1, contents-uniform-outcomes-grid5 above
#   contents-uniform-outcomes: the one-sided exact sign-flip test over the 5
#   paired differences (it can only hold if every seed is better: the
#   smallest p is 1/32).
# - Expected from the pilot: about +0.25, and the grid variant near the
#   issue's per-task 0.80 (not a test: five seeds).
learner: learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [4006, 4007, 4008, 4009, 4010]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: contents-uniform-outcomes-grid5
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents, grid_skills: [put], grid_cells: 5}}
  - name: contents-uniform-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
