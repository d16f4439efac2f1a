# Eighth pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run.
# What stands: with high_level.state skills_outcomes the high level grasps
# yellow after two stage-finishing puts (sixth pilot), but every variant still
# stops most often before yellow_in_drawer. The low level regresses Put's
# theta onto the mean of its positive samples (eq. 2). A second or third
# block's successful puts lie on either side of what is already in the drawer
# (the expert aims at the centre, then 6 cm to one side, then the other), so
# their mean lies on a block already there: the block perches.
# Question: does a grid head for Put (low_level.grid_skills: [put], 15 x 15
# cells over its 14 cm box; theta = the most probable cell's centre, trained by
# cross-entropy on the positives' cells) make the second and third puts land
# where there is room? Only with input: target_contents: with input: target
# every put reads one input (the drawer), so a grid head can only give all
# three puts one cell. So at the seventh pilot's contents-outcomes (gaussian
# draw, now centred on the cell) and at contents-uniform-outcomes.
# Controls at the same seeds and scenes (the keys added since are off there,
# so those runs stand): contents-outcomes in outcomes_contents/ (mean 0.49),
# contents-uniform-outcomes in outcomes/ (0.34, 0.54, 0.64, 0.52; mean 0.51),
# final-stage success.
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/grid.yaml -j 2 --out docs/results/benchmark_pilot/grid
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-outcomes-grid
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target_contents, grid_skills: [put]}}
  - name: contents-uniform-outcomes-grid
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents, grid_skills: [put]}}
